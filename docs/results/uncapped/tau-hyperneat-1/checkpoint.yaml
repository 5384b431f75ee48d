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

rng: 16403808593401968447 6420664002211701163 5491811220378044765 8356391937633004643 3100939200070024054 8411306423492920056 1406337354533493280 13308305816980123056 10824176546836569754 10404643640616933771 16695307456267373085 608117216805479332 8479240005548946208 2565219228139527175 8905857919569152960 7637423182285070932 8355180881363653677 17711237746170949185 9044185767403770032 1497386398129271282 10319136126706898170 13072389655662400863 9071113995503022497 1046606615695412626 5180194568523171931 5784950574653553388 5867483585407254888 704923806138053592 1370493280539609042 742022560859240475 6313402073169625005 11041458467404909397 14537820962993686852 17835252372743856587 4975201417863172599 18077211658810434782 2455945173358896838 15601010728908583533 2993038080189127593 12906064788428033120 17099236111246464458 18067674887056188798 3400593607035656085 6221212315484901762 2075330756752359764 14164907454722513657 6985416076577798878 15395592015228289987 6104298314633909526 2375895963518780263 1409621759707582093 1816469136184555462 1607633819222519027 2219188676097995520 18127432580094784999 857965763712200977 4603290920818141147 6596368823119347102 17671464134550044803 11643354665434903888 7403855226806018159 1359486171408180494 5581809274570441174 5327324314016120413 11928928877581477806 9682404061222250793 15556675876227511075 11769948195618252764 11265083556621796120 3758263110172272681 319683678583026902 15676634755256022888 6603566364544763180 16937638283988769237 16249703229167908160 14980213849218664234 12935139846639708392 1629320778333118382 9689370093685128260 433706104588071354 2040336951020640834 6334678308375815686 4173970899664330640 4927673008770431228 17458722968664420573 10769991481222674936 14568822011078605555 10380644478550188177 15930506605593490333 4026588465790189240 8840186767962420615 18243205015374045263 7150250137616755703 8248373666412342916 9839847889169959172 4340067099307675486 17573564038381947659 4749829176576152913 10286562602412809691 8795006017003459952 6412754786475744857 12461020914889988435 14929000941991273988 810519730756102169 7741431757661759354 8422338084297270060 10499651983777561614 4575079119320982459 14628411476645208655 10080004340533202290 17078010813742147201 14360492509257117361 11404000341139241387 814917993451598246 14706616099880968188 9994364985007313029 9670657488484772621 682654310252894773 15354543441397422383 6941827939861496834 12251735490347245293 7847930217220024349 7519088547679055389 8990504578566628278 15409042428344670347 13238000709250609623 12071156143251252126 12761303261979482963 14024633484510777727 15826573789611889627 10357026133869035653 8370287380964280472 2838857869911552734 7883730675354506155 7225341588754397398 10101018496541849541 4536054299122875164 11707752512203225328 10434233060337814209 15877978412829285216 6992188396490018155 17037784080111976713 165094314496615240 6771988136895371812 6161282547019508899 8144405543037426911 12698977449098760555 5892949196646581768 2791748150641542607 14073916124329759898 10945704145573345968 176308592868034219 8872785379784052570 2724877171233244377 11655261017872094262 6136483872203490025 10879629779663641236 6034778265451613318 6773973802017647779 8291066746975352159 8232252920047697644 11106934835354565177 11287609739556512066 2937265571456863752 12447803665951399445 6335303878000593738 6134124339633983200 9722980456530379286 17372750164906020682 13295599658242329311 2272394495233838067 3169390522096990586 4693491720168865033 11552733702376496486 14857948571015365201 13512157489757524910 2337524378764846606 17355576489364902999 5663425147170835666 2934301100469491396 674454483585296735 5179362913640652920 4605763112762538027 11222335167389671890 13008046440290740396 11978006185338710670 11161819065989841542 8033607387281669404 14286300358363933184 5715227025596525848 8468498537498904891 7375780131524370416 3289700045915998232 13362500105856136700 12131780829387090240 3977380727965179938 15524070937751532913 10653805679618096427 9415677471820572951 8753056242253071448 5176911239828793880 11192633812604563119 5195375869609496166 4422339214829130524 18168317244508668182 11039256111339063122 7960558109676729322 12372798290153310191 17357418173349465205 2719680471551672081 14322899353673502933 6856077809882727881 14828066884988466059 1668707829467515133 5577916280373566994 15840468743214522047 5191631549048525733 13743449138900034688 11921559493584126990 17546256111126390183 2140239929782011393 7949726981022063337 12203912167049162241 5543077890674895270 8336963102285956949 10669225347237052575 14159687071821528416 15712063070173388324 12377865599079520697 10985426512956297948 5658110391510762833 14665897499412957857 8537558089382982343 17978138595081981927 4508068240256889002 8046190782450382332 10849874406163481546 4389958136062935367 418864349940952264 6574584704117984730 14147456946502992671 17471396075663659550 1155869399778802158 4303587402313768046 6033714025187086937 6594034958783404751 18385484130386276574 2070479357184835641 10171335561631424214 3292013379226743708 3960951729294815020 1381933742823640253 11288677642383387989 6044178843016662849 17420518888979828595 13133514682041614881 3848409772623641035 7439597508022684250 9663123129041992428 1566637542787229127 14208802376340022928 5325450395115021422 9260538427396864458 7171739279915833507 1083197743537483455 11716406343821224762 17811740479137516073 10980150251163681578 16563251712098370298 12613492279928522341 3486672777837028150 1106250301211737423 4303678345550371459 3421108853206682003 548643660411190809 10528668468102461092 14504405479376139492 7239809074614036349 4450231171971629780 4372496990601466305 3097584856287398547 3732575092153166956 1865777738312512965 12117608308138235177 4756577654903692200 15531084458951210425 13817902185971609346 5008052401106125460 5789129570768745671 3394372521961691753 12740003338423324659 6508737281409750908 6491875024573996591 1608203786239929900 3854503092115752674 9196705978336055448 1175097047576617364 17939584395015158617 9300331771977810527 10550226337632508845 106244043630393583 11455064667017149306 4262851483066171039 7922022254212878856 10541286327622421327 12701677127352920733 11823037255779127710 17730499380191590158 13648027450947923282 8793106443123070848 10219555180694886777 10723868422470426783 133
next_genome_id: 10100
next_species_id: 158
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 12, 26], [9, 7, 21], [10, 6, 23], [11, 5, 25], [12, 8, 27]]
  splits: [[3, 5, 11], [3, 7, 9], [4, 6, 10], [4, 8, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8538096996127963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.390835115023499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33395476062556906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6521837101804543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3964767461410634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.702227166699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03988962351398251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27086926320396776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8610646435744738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20153883666012457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5351982153920789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6809631430006428, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13761287515396115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1195870215109283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5548406260589265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.390835115023499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6521837101804543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3964767461410634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.702227166699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9074279252213242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03988962351398251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726124877856538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.634438281730415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.928120986152575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5532145535828603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0214820978811538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11578522075792261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.279870206450659, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48161620072758005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.333054944082473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5819899532234776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8910218876820142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03886827668662196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.540306903919429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25743969973818936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27086926320396776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.603303338152668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8991060875666606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.178584919278092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3122321222413431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3433162606275397, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0722761764531388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9298723693680394, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8538096996127963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8460647526595944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33395476062556906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40391567576311105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0654366906539858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11309520066606737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23712009581267204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7136618441057736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.421847349455108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5351982153920789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6809631430006428, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6649116880845443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8538096996127963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.390835115023499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33395476062556906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6521837101804543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3964767461410634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.026221576527297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4825197882345008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.186431878890156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8610646435744738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20153883666012457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5351982153920789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2908498043059635, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45081371603545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7497121149507411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1862196856827103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24670947940418617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1863509054804293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6992295005620209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726124877856538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.084956068829803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9177796164023138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4374251209676996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9722853558029783, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0808820593875599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07242118555759647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49290824707753744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3306389671070964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6081480439628456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11528280035791993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3629651322743627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3937198252132804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.870259775373877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25377592001362487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2576027354122241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0242225868751231, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7738808661251104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07242118555759647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.669194561735126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2320359649053323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5889471448624408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1863509054804293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03239089410391365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3629651322743627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1156436930137876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.008698826325224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3103684244716098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4374251209676996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2908498043059635, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2756914640712843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23695080896109744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7497121149507411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24670947940418617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7933220315353278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6011564607964153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17981243933265856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726124877856538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.67791467189544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.270699253961772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27653685715392784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2546993965308032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02724968587432175, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6961112484166017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44930210451769637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5488848443221571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5479807285784948, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49320883747813515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6081480439628456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03239089410391365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3629651322743627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0711121405148471, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.894376595571811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1960220399022211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6354981986396051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2908498043059635, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7497121149507411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.035769154708308215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03239089410391365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6665390839263272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.928120986152575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5532145535828603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12912527278759262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.279870206450659, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03684961635940254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7497121149507411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24670947940418617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.988370477151219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03239089410391365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3629651322743627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6683798411379955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8580703275664496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.92571500127092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4374251209676996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24457058665005124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4744763078955132, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07242118555759647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.390835115023499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33395476062556906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6521837101804543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39660743263104775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03988962351398251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27086926320396776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.171449524424475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07748694338526652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20153883666012457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12912527278759262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6670328874062589, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9366778013412682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7497121149507411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.495523237092863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2038722964783543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6081480439628456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3758864317228496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726124877856538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0057821735665993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.487713884487987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.870259775373877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25377592001362487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24457058665005124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1278287508140123, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5086194277433643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8307784456406566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.390835115023499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33395476062556906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6521837101804543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3964767461410634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.702227166699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9194539896121597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03988962351398251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4931759497971565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8610646435744738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20153883666012457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5351982153920789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6809631430006428, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7694961326295611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5659075028050992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3193622200410093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21151315467607987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.035769154708308215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03239089410391365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726124877856538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.761064502092834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24771965417856467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.928120986152575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5532145535828603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12912527278759262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.279870206450659, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5033592162785667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6244148545826835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3981170284269258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3377648832650537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3964767461410634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.346158182521491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6570981288158191, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03988962351398251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8230627965739634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8610646435744738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5532145535828603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5351982153920789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8331804984032275, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07242118555759647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1103173393985881, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03239089410391365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3629651322743627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.008698826325224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23015017141420013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09518674241834968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4374251209676996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2908498043059635, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47542272878220443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0970539935272046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07242118555759647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39203937232866093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1863509054804293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5235903945943491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.18716356228514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.008698826325224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.910065904512191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3103684244716098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4374251209676996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2908498043059635, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48161620072758005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4249551244421306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9066348134428476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4280803228244867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5267627271409031, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2428213104719532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6011564607964153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03239089410391365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3726124877856538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5085014499905065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3576266422295392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.315459432714697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5532145535828603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8520543247812661, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24457058665005124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4347528513128067, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3752004004684744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7710025302504107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9926663345523703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.195300703860318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2282503643965783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5899789221312881, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045786464177375974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0280923120929772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3533233509704713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3752004004684744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7710025302504107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6968732050746103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.195300703860318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.595386806053969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5634086326452218, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6624250203198906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0280923120929772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35933747919227954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3752004004684744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7710025302504107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.326807445222733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4870821259458755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.030988731005895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5702526657972564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.904596328940696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5899789221312881, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045786464177375974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3538794323828234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3533233509704713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.301267518116885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6119819384791552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31071783663540326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.599914132949736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9773709835368816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.345939043409041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8131439227388626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.915337277859904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14293322506815018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.044669195889339375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.388846005919934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9864749228769063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6043075311982599, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.301267518116885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.752434156276412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.009754074457835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.047337496526298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3274899883321637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10046172700704988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13124228651435765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9792034668710294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33786386100203397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1124103210363618, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7886903810808685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33458810201530426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31071783663540326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.230119481911997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23624734737219472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.148591111469023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.307028358312622, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6562309168098466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4205790957377515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10046172700704988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.42319957204715286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5481860863312102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4350887250871547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12244505512265265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8825329072535708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7710025302504107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4035746350093996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3485274490820953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.195300703860318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2666328406550895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.42214074218772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.2892924492126685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5899789221312881, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045786464177375974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0635190845715408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3533233509704713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.301267518116885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.055389823084353085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9509521210415249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8347146136795922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.563385989909455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6968732050746103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2203597968110969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40130280914432026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.792269219708639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.595386806053969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7221502642350927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0037027724861592864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13124228651435765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1530621587726184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.549495194995926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9926663345523703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6968732050746103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3156165762980896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2282503643965783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.236210746211665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045786464177375974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1530621587726184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3533233509704713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.335877404499384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31071783663540326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.862921268099247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.595482062419734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8841766132671083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.044669195889339375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.388846005919934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9864749228769063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4081666329786644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.335877404499384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8890405921962794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31071783663540326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06574490061106536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9602903588523511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.595482062419734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7011294389698262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8673879875001692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2282503643965783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9289855847402075, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.044669195889339375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.388846005919934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9864749228769063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.335877404499384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3376477293140414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5037421844275198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9970857958439978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7947336485994542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9281080959777614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.750655872657905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.846242136826679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.388846005919934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.602072581013414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.301267518116885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8347146136795922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.643938102551248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5376147653961394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2203597968110969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.595386806053969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14293322506815018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10046172700704988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13124228651435765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.565468255360183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3752004004684744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7710025302504107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9926663345523703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2966117441813157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.195300703860318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2282503643965783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44673248799791243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045786464177375974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0280923120929772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7909363126246334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3752004004684744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8276449080502699, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9926663345523703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8215140547585049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0158444614469238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6968732050746103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2203597968110969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4422243888967612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14293322506815018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4809957415602915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045786464177375974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0280923120929772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.301267518116885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15177396292800976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8347146136795922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9862342797909505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2203597968110969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8428292022934105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14293322506815018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10046172700704988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5433365715779077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1530621587726184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.301267518116885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32776217264865926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7144010171064503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11350152615030984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.927985830724064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.595482062419734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0202943937957833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10046172700704988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13124228651435765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9864749228769063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5181917363187969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2545689705232166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9926663345523703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8347146136795922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6968732050746103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.195300703860318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7040487001941441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.595386806053969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028776758766978522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10046172700704988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7674017035917436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7112187859285894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2232602879323886, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.335877404499384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1273918459720374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2450369274227127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2351848970492245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.550160416297148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.595482062419734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.221428639262103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2692243240407124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.044669195889339375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.045786464177375974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0280923120929772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4242796119546965, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9756545644297562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7718433657985668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35085818843982475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6397043115176442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23480317368237547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21483449750696995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5925545089614588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4191228123956716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6968732050746103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2203597968110969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9317022618785515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4381080481442652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.595386806053969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14293322506815018, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10046172700704988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13124228651435765, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.191096777662548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19400662277453046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6821744388988797, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5729915722840075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8448073838702315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6217764185364298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.625876906473272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6125746356072446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3914865149539761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6280847080546489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4145261113846019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.062015657323958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3460409999581806, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01882598676797352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5729915722840075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.106995212508931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0294268895337686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04529929863322424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4313829992427483, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.625876906473272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6125746356072446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.271659310675557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6280847080546489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0751186954015719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.062015657323958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3504107412235584, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8509775181100505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47004547257034995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5787679402683736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.404880330293235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3964886892946772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053102504387100624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.239922308482451, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04757581545545575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.705403179178071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8864376608791775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2202460029349194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3593014095686224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9664141430574871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9688053957256949, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04083962699950812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4911973871475026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4871233233537712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3148941285794344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9247562697632393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053102504387100624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8832601892252024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8448073838702315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6217764185364298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.625969382959874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.750270179753545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4248815977140468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3989610771704732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.789554803391543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4145261113846019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8326246313973389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4443547295477787, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1994733116999967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8312112584720075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.155572699737541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053102504387100624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04757581545545575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3903774506524438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27948802451251087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8864376608791775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0170085393415338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3593014095686224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27824337303524294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2229785424799937, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8509775181100505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.722954246135896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14737971392471194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3964886892946772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053102504387100624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21092041914832438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.424843790485718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4582301808335136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1683337315304945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.705403179178071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7178488655133792, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8366605626748355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6313988493839396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3182185343689048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9664141430574871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14702001823481609, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9526409413105281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5729915722840075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8448073838702315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6217764185364298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26641813616558463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.705403179178071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6125746356072446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3914865149539761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47277699745641555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5921228786658277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3460409999581806, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.859283114928908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1217881145837747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5729915722840075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2368262747560108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05639596625776666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2189870393699879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8233944816454739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.157915111527767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4582301808335136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6217764185364298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47692142761730394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.625876906473272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8394651130028645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3914865149539761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6280847080546489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8529635927285237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8326246313973389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3460409999581806, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.068823982527126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053102504387100624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8233944816454739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.424843790485718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4582301808335136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6440439752529787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2638314568498346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.750270179753545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.277051343301309, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4378450281180999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0019421362742404, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23977679590358336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9664141430574871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39160056131745763, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5729915722840075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8349640288434866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1792028211998246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7562657168177364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1997143671381245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3645862379365474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3914865149539761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6379154464488949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4145261113846019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.062015657323958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3460409999581806, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4172434446468554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43651387635587685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.336407616342752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3917881503778976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8233944816454739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0940627157047889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4582301808335136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6217764185364298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09221296892857372, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.431043048363791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.266595799371732, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4248815977140468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8590655503378235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.00016105404770361265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.062015657323958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44200274545278906, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7975222741074341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8018544622344862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3236785620759717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18895768400121382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9606077078279118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.964038223519882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3914865149539761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6280847080546489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4145261113846019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.062015657323958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16280340556098416, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4948126170540563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8312112584720075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5227804581179356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2963756607936452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7111013903849739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4968106618177082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6928213312734309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1683337315304945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.625876906473272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7971055388090957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.601869880581152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36156129575009865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.062015657323958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32207317100657507, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.305135208178231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8820822648644714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8233944816454739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.424843790485718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4582301808335136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49173612869676053, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29471275616818776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.705403179178071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.750270179753545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4248815977140468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4562198521759607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8326246313973389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39160056131745763, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2220845548076236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8125251418592874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.506471060045273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8421187552992695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.016438867760391565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04757581545545575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6217764185364298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8317559017878207, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8864376608791775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.49747952416757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6280847080546489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4667392082358517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3593014095686224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9664141430574871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3460409999581806, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8509775181100505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5761088768270728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4956482577028787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3964886892946772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12110021930739304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04757581545545575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2162406046946186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3980030488871593, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.705403179178071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4716517146232704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2202460029349194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2179463807924593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3593014095686224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0385362022451137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2229785424799937, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8509775181100505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8312112584720075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9919963198599001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053102504387100624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4858596658018993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09280487904495147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3574481745779008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.705403179178071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8864376608791775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2202460029349194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3811205118269392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5027546502297304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.482820797717546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9664141430574871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2229785424799937, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8312112584720075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.984164126794286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38721446346633537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8233944816454739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.424843790485718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4582301808335136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1683337315304945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.705403179178071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.787760793608909, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4248815977140468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5119265767203007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36156129575009865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8326246313973389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39160056131745763, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8312112584720075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8233944816454739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.424843790485718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1683337315304945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.625876906473272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6125746356072446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8143603261996377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6719791610839453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0908297628944454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.062015657323958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.506239938885291, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1498762401184825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9103984884013493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04757581545545575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5903030307964503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8864376608791775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7906761192719098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0552540788055826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5773637765093683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9664141430574871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3460409999581806, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19074868195879693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.656825132849205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.053102504387100624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8233944816454739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3758881687023778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4582301808335136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1683337315304945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1572158029873145, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.750270179753545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4248815977140468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1237337372032605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.913648962804321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6607932831013286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8326246313973389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39160056131745763, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5729915722840075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2836053757937256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8448073838702315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4582301808335136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1683337315304945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.625876906473272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.750270179753545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3914865149539761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1807502607637248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.48069780498757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5211887779509116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8824565136759642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06887375338728313, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3465205030514351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7888713194778099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6104219778980672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0458294047084982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19950812617536928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2514122596872046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.683524935586672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7294164100425977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3914865149539761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6280847080546489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4145261113846019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7629207008092349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9639893992954925, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0323762021548486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7938140738968706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6125856825461666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003645161121388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8857977093150657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1585884383901686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6217764185364298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06760222705183952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.625876906473272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6125746356072446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3914865149539761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6280847080546489, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0042587383757713, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2646039396468325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.062015657323958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3460409999581806, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7213267395516036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5771288445494465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.147302159511388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8822811875731695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1331856069951538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8912479522713843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2482390680341017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4278320633863304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9813407377202075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.952420817987651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.745457896025189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13441275192053626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36847470235077945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19187805467009222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6823531813483579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8427621902425042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.072964980592591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5373523032058769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08382151110790703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4537605293774818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3537675057187921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540690619958627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9125060165259811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3075893723368042, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7213267395516036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5771288445494465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48392032200246815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.147302159511388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7343184784933651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8674220418126455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8478476943637634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8912479522713843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6706544688266565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4278320633863304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9813407377202075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.702583628921892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.066898455927597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.952420817987651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3076691063610173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5675141058133137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36847470235077945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49868628011466737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09770734129351766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03384799821309192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2319874059829402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2576276637646326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12176196476131307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5233502515223134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4853924527580975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.868367767243336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3538370636753534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6834953079582822, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.377533933663182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9270979890787134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7213267395516036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4952189072567581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.409329583655612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7970202725418842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1902261339949473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8822811875731695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2871856454481068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2482390680341017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0790800977879265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5755043682515435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.952420817987651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1668449222603439, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2469078188358287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.575888431143445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02647487397832382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.820832714683727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23660894631179408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26617810109367346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2576276637646326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6128182782202574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48111906651477754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7782967780072565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6040356375805123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9994412938585614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9511604365412348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4952189072567581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23976814702577265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06232482008171136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1902261339949473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8643793469888745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.642652139761657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5605975799850464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1104477133997948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.261253311116297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8004642592796912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4325899187749387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.81332971422436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19187805467009222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.409329583655612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7401663737372854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9962791477846766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2576276637646326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.55357411891325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5373523032058769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49474461350424614, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8004642592796912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2433433574370185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23660894631179408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.147302159511388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2576276637646326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8912479522713843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4348942751328416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5233502515223134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.894791775949735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0721518464878304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8829597828732654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159476811924376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5771288445494465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.147302159511388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8822811875731695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4794420443174152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.409590010108184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9238330981106041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4278320633863304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9813407377202075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0402467419382815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.745457896025189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13441275192053626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6247731483822576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19187805467009222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06569894090256789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5093555568581067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5373523032058769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3327148978249503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2924469140379236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3281287999622022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540690619958627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8331367952143046, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5995724478024926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1167881141348504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7932627496618887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5713347241300648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2576276637646326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.185877902000599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01627387294590321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5373523032058769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9916911369479915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3538370636753534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4537605293774818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5379784911906054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8349021189629287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34966518934234414, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4952189072567581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.409329583655612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7932627496618887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1902261339949473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6881977185042092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.065313720747429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03817658639359661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0790800977879265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5373523032058769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4512539300565225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6485720989445425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9223268085306352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8829597828732654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7213267395516036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5771288445494465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.147302159511388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.060584122145837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8822811875731695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.144592804255098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0814536028438146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9813407377202075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3239811583591307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.952420817987651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3538370636753534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.745457896025189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13441275192053626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23660894631179408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.219975650372346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7932627496618887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2319874059829402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2871856454481068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7012978887006805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5233502515223134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3017756685281868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4537605293774818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8829597828732654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4952189072567581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.409329583655612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7932627496618887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1902261339949473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3118283991904087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2871856454481068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.964367775883343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0790800977879265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5373523032058769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.9814867880233455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5239001310200436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8004642592796912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3537675057187921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.815798671292439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8489956380539705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19187805467009222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7932627496618887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7839173811988052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2576276637646326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7395050530178273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3109149153684207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5373523032058769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.80983738925645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4537605293774818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9645302548876193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.540690619958627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2433433574370185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7638614080913948, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7446329088895762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2319874059829402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2576276637646326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8945733698134841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3017756685281868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.340316187549813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1586925848964307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.436374672456638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4537605293774818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8829597828732654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42737185681066703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5771288445494465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26617810109367346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5130669759832168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1331856069951538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11935527046417341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4278320633863304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9813407377202075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3420472916164927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.140642139337664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4344893848419034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.745457896025189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5198801035277663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.274046683657329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23156811205297068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23660894631179408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26617810109367346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2319874059829402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8822811875731695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1331856069951538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8912479522713843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2482390680341017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2988206437194283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5233502515223134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3017756685281868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3538370636753534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4537605293774818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8504018624926857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.652472484425139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4952189072567581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4672441646208805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26617810109367346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2319874059829402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2871856454481068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8592395328383395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5373523032058769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1179902190817304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8004642592796912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3537675057187921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2433433574370185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4952189072567581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.409329583655612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7932627496618887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1902261339949473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2871856454481068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6214285842181264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0790800977879265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29704324944344596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.9772605854222336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3796263716910877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7505477267420684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3537675057187921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2433433574370185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2756404199254299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3056350509363863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2817136404148667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2319874059829402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30093779862437664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.588925671530759, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.717705368281274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05567475816791162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3017756685281868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8491498894704286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3538370636753534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4537605293774818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8005417416913663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6445658729273533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40778255128365176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6171313348758221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9057790481854329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8991310954482219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14015755547181358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6367075676828063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3366244149731097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.595536342520397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1355117222673532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6844259063695313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9241604756656713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7117633857788379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35820697239770594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.588337818888217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.327353902943214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6876639465280059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9662219488248869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4619481867478634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4027484800396102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08707605834555701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8411340531476974, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6171313348758221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120411542968744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32735470478558637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4414798710002469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6367075676828063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2881407821922517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.595536342520397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1355117222673532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6844259063695313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9241604756656713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7117633857788379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16691807230211902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8696731923813306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.327353902943214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6876639465280059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9662219488248869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4619481867478634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4027484800396102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5314332367932424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8411340531476974, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4798119265160588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120411542968744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8991310954482219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4414798710002469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6367075676828063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3157069867087687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.595536342520397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1355117222673532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6844259063695313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9241604756656713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7117633857788379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5711785077859475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8696731923813306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2597207814550939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6876639465280059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9662219488248869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4619481867478634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4027484800396102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08707605834555701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8411340531476974, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8943146450549248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7827503758400427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5864492982894236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5552723101218672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6367075676828063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2881407821922517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.595536342520397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.241211965860159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7418311205586776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.777822920016139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7117633857788379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5711785077859475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6081102715298004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.327353902943214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6876639465280059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2581422738541703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4619481867478634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1004571739934983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08707605834555701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24759507120550528, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6171313348758221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120411542968744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8991310954482219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4414798710002469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3757364791980042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2881407821922517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.595536342520397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1355117222673532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6844259063695313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9241604756656713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7117633857788379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3445524176869036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3153064021921135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.559139491717683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6876639465280059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9662219488248869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1125404246234685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4027484800396102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08707605834555701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8411340531476974, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6765629063360745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0120411542968744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26201477734419265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4414798710002469, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6367075676828063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1647751770955512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7963244319819593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6920736337321837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6844259063695313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9241604756656713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6656346109160327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.096595526479983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8696731923813306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.327353902943214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6876639465280059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9662219488248869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9478702038352436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6700593936917838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2430168995508326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8411340531476974, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43055991556360773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6361161851898719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03473869829347814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15399495580316935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2897797662013053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9060922760063104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7583622206145975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6635896822419902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5740067189052073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02871910508009523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9083528972384127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1109072436690535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09100257363997888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.099267933731284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4657718309089938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.551522695900089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9734693449226646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.639082977290785, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43055991556360773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6800690019783863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8969312938297106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2897797662013053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9060922760063104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7583622206145975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7849368255289744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5740067189052073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02871910508009523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9083528972384127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7503961903084604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09100257363997888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.099267933731284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9589802311868358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8897854483939154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9734693449226646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.639082977290785, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43055991556360773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6361161851898719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.041534087552149546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6727214808561385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13373579317194909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9060922760063104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0011598035572181198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6635896822419902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5740067189052073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6017572614942577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9083528972384127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.652185400446591, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09100257363997888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.597172924846828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9589802311868358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40178744378361425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8132753174219858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5518497776923714, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1172632402962628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6361161851898719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.029122791775882173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6418300600040145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2897797662013053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.113231978291611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9060922760063104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7583622206145975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37507648826761775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6635896822419902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5921670507872503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02871910508009523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9083528972384127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7503961903084604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09100257363997888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.099267933731284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.654020624811963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.33615560864145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3178017376031832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6296559926004972, enabled: true}
  - id: 10097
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43055991556360773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6868141170449018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15399495580316935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2897797662013053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.399180609809896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9060922760063104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7583622206145975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6635896822419902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1255960262882045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5690260665891086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6631354002094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7503961903084604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40239160507505645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.099267933731284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9589802311868358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5295270056211203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9734693449226646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.639082977290785, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43055991556360773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6361161851898719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15399495580316935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2897797662013053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6882226499684143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.325475763128939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7583622206145975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38473476570581044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8363152221096262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5740067189052073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02871910508009523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9083528972384127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7503961903084604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09100257363997888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.099267933731284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9589802311868358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8897854483939154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9734693449226646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.639082977290785, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43055991556360773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6361161851898719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15399495580316935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2897797662013053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9060922760063104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7583622206145975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2335923814301606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6635896822419902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5740067189052073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02871910508009523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9083528972384127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.069255059131335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21405823045974592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.099267933731284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9589802311868358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29798211846989286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9734693449226646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.639082977290785, enabled: true}
species:
  - id: 28
    best_fitness: 24.372861612698003
    last_improved: 69
    created: 19
    members: [10000, 10001, 10003, 10004, 10005, 10006, 10007, 10009, 10010, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019]
    representative:
      id: 9904
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5726275967530814, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9304032497502599, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5205382501911344, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.24228475363513213, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.33395476062556906, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2482676222396902, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7189720418318379, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.702227166699739, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.03988962351398251, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.27086926320396776, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.3388158170788644, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3727351024085603, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4088320417476862, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.1306020981781204, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.20153883666012457, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5351982153920789, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6809631430006428, enabled: true}
  - id: 114
    best_fitness: 13.625444214953319
    last_improved: 98
    created: 75
    members: [10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.301267518116885, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.20714375625517012, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5563935992135579, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3933971833040901, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9926663345523703, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.10083295373511389, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.15506432764348768, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2806256834925596, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9753575357046274, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0829607138015396, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.195300703860318, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6101624435145057, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8828764971478344, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.386092932582065, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3675312326734962, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5899789221312881, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4332470973434086, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1530621587726184, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3533233509704713, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7473645103049971, enabled: true}
  - id: 128
    best_fitness: 14.320811371884554
    last_improved: 98
    created: 83
    members: [10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9928
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8112017632694881, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.14060124065002444, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9476777554629092, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9769459762048099, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.936588821631053, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8068578496012704, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.053102504387100624, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1000096289478885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7554761380609052, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6077499310690073, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.48587972997117634, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5029659161548272, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.625876906473272, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9591558175940067, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8045904173372644, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6280847080546489, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.474709998540364, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4145261113846019, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0622799471537017, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5996629504010802, enabled: true}
  - id: 135
    best_fitness: 11.86005604744506
    last_improved: 99
    created: 85
    members: [10064, 10066, 10072, 10073, 10077]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.47620992122873, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5771288445494465, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.9816624989651426, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9079284441908642, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8537562801946565, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0954116788543993, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.591696955270328, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1111566675467797, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.29584283625443053, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.326900670245836, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.6467516864700844, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.952420817987651, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1726801319592197, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.745457896025189, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8894837121118635, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7617288018787048, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.36847470235077945, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.34053580798625843, enabled: true}
  - id: 145
    best_fitness: 6.704737448511741
    last_improved: 97
    created: 94
    members: [10087, 10088, 10089, 10090, 10091, 10092]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6171313348758221, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0120411542968744, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8991310954482219, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4414798710002469, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6367075676828063, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3061493461512785, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.595536342520397, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1355117222673532, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6844259063695313, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9241604756656713, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5909448542719193, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.17532157252476083, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8696731923813306, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.327353902943214, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6876639465280059, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9662219488248869, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.4619481867478634, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4027484800396102, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.08707605834555701, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8411340531476974, enabled: true}
  - id: 149
    best_fitness: 3.0543848360869106
    last_improved: 96
    created: 95
    members: [10065, 10067, 10069, 10074, 10078, 10079, 10082, 10083, 10086, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.43055991556360773, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6361161851898719, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4870056177890574, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.15399495580316935, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2897797662013053, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5052793775788238, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9060922760063104, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7583622206145975, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.23894454900841822, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6635896822419902, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5740067189052073, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.02871910508009523, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9083528972384127, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.7503961903084604, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.09100257363997888, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.099267933731284, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9589802311868358, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8897854483939154, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9734693449226646, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.639082977290785, enabled: true}
  - id: 151
    best_fitness: 23.06242238850207
    last_improved: 98
    created: 97
    members: [10008]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5621206783536924, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6173309665714547, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.07242118555759647, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8717005384374374, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.03138684660957461, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3964767461410634, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6011564607964153, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11528280035791993, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8702810804132259, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.43636334313304004, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23544208341094475, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.910065904512191, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9060881383678556, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.23391370020730728, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2908498043059635, enabled: true}
  - id: 155
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002]
    representative:
      id: 10002
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.48161620072758005, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.333054944082473, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5819899532234776, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8910218876820142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4941048058327906, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.03886827668662196, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.540306903919429, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.25743969973818936, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.27086926320396776, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.603303338152668, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8991060875666606, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.178584919278092, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3122321222413431, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3433162606275397, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0722761764531388, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9298723693680394, enabled: true}
  - id: 156
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10011]
    representative:
      id: 10011
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.03684961635940254, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7497121149507411, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.9096824346903292, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.004628136681974926, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.13150409752632142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.24670947940418617, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.399843454891216, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.988370477151219, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.03239089410391365, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3629651322743627, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6683798411379955, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8580703275664496, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.92571500127092, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4374251209676996, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.24457058665005124, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4744763078955132, enabled: true}
  - id: 157
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10068, 10070, 10071, 10075, 10076, 10080, 10081, 10084, 10085]
    representative:
      id: 10068
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7213267395516036, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4952189072567581, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.409329583655612, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7970202725418842, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1902261339949473, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8822811875731695, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2871856454481068, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.622882518070102, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2482390680341017, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0790800977879265, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5755043682515435, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6218688992861431, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.883962075706879, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.952420817987651, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1668449222603439, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2469078188358287, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.575888431143445, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.02647487397832382, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.820832714683727, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7818059239262514, enabled: true}
champion:
  fitness: 24.372861612698003
  generation: 69
  genome:
    id: 6906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8538096996127963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.390835115023499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33395476062556906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6521837101804543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3964767461410634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.702227166699739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03988962351398251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27086926320396776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8610646435744738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20153883666012457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5351982153920789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6809631430006428, enabled: true}
history:
  - [0, 1.0199992249391605, 0.015142921378953497, 0.11049526111993656, 0, 1, 3, 6, 20, 0]
  - [1, 6.9369122410378905, 0.08841041140928083, 0.7007798608976874, 0, 108, 4, 6, 20, 0]
  - [2, 6.9369122410378905, 0.13601530982757035, 0.7810684285536119, 0, 200, 6, 6, 20, 0]
  - [3, 6.9369122410378905, 0.186261473399848, 0.9603637906662328, 0, 300, 9, 6, 20, 0]
  - [4, 6.9369122410378905, 0.313489416253684, 1.082007998430116, 0, 400, 7, 6, 20, 0]
  - [5, 12.716257277231897, 1.0316460254653301, 2.561175819220201, 0, 557, 5, 6, 20, 0]
  - [6, 12.716257277231897, 0.7049465734968386, 2.076455651579633, 0, 600, 6, 6, 20, 0]
  - [7, 12.716257277231897, 1.285393920565162, 2.350936930746178, 0, 700, 7, 6, 20, 0]
  - [8, 12.716257277231897, 1.2643160760071084, 2.3888452427884115, 0, 800, 4, 6, 20, 0]
  - [9, 10.796327040977571, 1.1028941703827064, 2.4396855098668597, 0, 900, 4, 6, 20, 0]
  - [10, 11.870805684527099, 0.9858030581588717, 2.521341308721702, 0, 1094, 3, 6, 20, 0]
  - [11, 11.870805684527099, 0.849532887390823, 2.317599065854239, 0, 1143, 3, 6, 20, 0]
  - [12, 11.870805684527099, 1.0625812649991473, 2.4492009859412915, 0, 1269, 6, 6, 20, 0]
  - [13, 17.01952883790338, 1.1697381293058446, 2.9628375627052304, 0, 1314, 4, 6, 20, 0]
  - [14, 17.01952883790338, 1.1015417869402175, 2.988973730607805, 0, 1415, 8, 6, 20, 0]
  - [15, 17.01952883790338, 1.1808716553221652, 2.8300249120991934, 0, 1516, 8, 6, 20, 0]
  - [16, 17.01952883790338, 1.3914673923632364, 3.008526220239625, 0, 1612, 8, 6, 20, 0]
  - [17, 17.01952883790338, 0.968034204621786, 2.7385660222279817, 0, 1724, 5, 6, 20, 0]
  - [18, 17.01952883790338, 1.415093983026274, 3.016857678577751, 0, 1864, 7, 6, 20, 0]
  - [19, 17.01952883790338, 1.1109722612793984, 2.9787593895072857, 0, 1974, 6, 6, 20, 0]
  - [20, 17.01952883790338, 1.327841774861248, 2.7475694066718246, 0, 2045, 7, 6, 20, 0]
  - [21, 17.01952883790338, 1.096942598310585, 2.559740188590108, 0, 2147, 5, 6, 20.01, 0.01]
  - [22, 17.01952883790338, 0.8997336194277021, 2.5170901744708782, 0, 2235, 6, 6, 20, 0]
  - [23, 17.01952883790338, 1.5412778559467184, 3.281455333699109, 0, 2362, 6, 6, 20, 0]
  - [24, 17.01952883790338, 1.4556997834589702, 3.071495666139739, 0, 2456, 8, 6, 20, 0]
  - [25, 17.01952883790338, 1.2974279071539467, 2.709449747807954, 0, 2500, 5, 6, 20.01, 0.01]
  - [26, 17.01952883790338, 1.3138816946288818, 3.0204822430551457, 0, 2600, 10, 6, 20, 0]
  - [27, 17.01952883790338, 1.5443978360096968, 2.9928670095713055, 0, 2700, 9, 6, 20, 0]
  - [28, 17.01952883790338, 1.7152897277284285, 3.1667535747669846, 0, 2800, 9, 6, 20, 0]
  - [29, 17.01952883790338, 1.5918375108300014, 3.346090024609182, 0, 2900, 8, 6, 20, 0]
  - [30, 17.01952883790338, 1.2310653079378393, 2.9114347334418476, 0, 3000, 11, 6, 20, 0]
  - [31, 17.01952883790338, 1.855452589146901, 3.4730298088659564, 0, 3100, 9, 6, 20, 0]
  - [32, 17.01952883790338, 2.029230555418268, 3.748385018158698, 0, 3200, 9, 6, 20, 0]
  - [33, 17.01952883790338, 1.668467724732543, 3.514650878750222, 0, 3300, 8, 6, 20, 0]
  - [34, 17.01952883790338, 2.139020978708071, 3.6607786210093747, 0, 3400, 8, 6, 20, 0]
  - [35, 17.01952883790338, 1.6899527803659884, 3.473989466445081, 0, 3500, 11, 6, 20, 0]
  - [36, 17.01952883790338, 1.5808202774798823, 3.4001212524334363, 0, 3600, 9, 6, 20, 0]
  - [37, 17.01952883790338, 1.950060856968601, 3.72606993352231, 0, 3700, 7, 6, 20, 0]
  - [38, 17.01952883790338, 1.5496941579343795, 3.4643872993024694, 0, 3800, 6, 6, 20, 0]
  - [39, 17.594133604658758, 1.9361327626616471, 4.126476734030715, 0, 3946, 7, 6, 20, 0]
  - [40, 22.217069312271143, 2.204745389110368, 4.253958606417202, 0, 4032, 10, 6, 20, 0]
  - [41, 23.700338801834842, 2.0791816803679364, 4.60590844943776, 0, 4108, 9, 6, 20, 0]
  - [42, 23.700338801834842, 2.757002721292977, 5.466670541481672, 0, 4217, 7, 6, 20, 0]
  - [43, 23.700338801834842, 2.507106206431445, 4.784100041481146, 0, 4320, 7, 6, 20, 0]
  - [44, 23.700338801834842, 2.6822693757394713, 4.898673952825562, 0, 4417, 10, 6, 20, 0]
  - [45, 23.700338801834842, 1.6552406019484993, 3.816231358724255, 0, 4516, 10, 6, 20, 0]
  - [46, 23.700338801834842, 2.213408343861138, 4.3371318512565, 0, 4611, 7, 6, 20, 0]
  - [47, 23.700338801834842, 2.2688114340950283, 4.2104813619094275, 0, 4720, 8, 6, 20, 0]
  - [48, 23.700338801834842, 1.9367895148975498, 3.8351900215984314, 0, 4822, 8, 6, 20, 0]
  - [49, 23.98586424434527, 2.6008562339864327, 5.063163756498984, 0, 4917, 10, 6, 20, 0]
  - [50, 24.049038714672516, 3.5560820052150484, 6.744620539049917, 0, 5033, 9, 6, 20, 0]
  - [51, 24.049038714672516, 2.3110918631861415, 4.964770368259081, 0, 5108, 8, 6, 20, 0]
  - [52, 24.049038714672516, 2.645433791737264, 4.785707995459056, 0, 5200, 8, 6, 20, 0]
  - [53, 24.049038714672516, 2.747417003478715, 5.412728326789717, 0, 5300, 9, 6, 20, 0]
  - [54, 24.049038714672516, 2.4503692113650013, 5.314612245284754, 0, 5400, 7, 6, 20, 0]
  - [55, 24.049038714672516, 2.536134393788148, 4.8939714352986075, 0, 5500, 7, 6, 20, 0]
  - [56, 24.049038714672516, 2.729198872927412, 5.522580363602931, 0, 5600, 6, 6, 20, 0]
  - [57, 24.049038714672516, 2.209052425523525, 5.07704392629995, 0, 5700, 6, 6, 20, 0]
  - [58, 24.049038714672516, 2.5422556017821307, 4.942488492021861, 0, 5800, 5, 6, 20, 0]
  - [59, 24.049038714672516, 1.4651353742082676, 4.0860064025126235, 0, 5900, 6, 6, 20.01, 0.01]
  - [60, 24.049038714672516, 1.748875328228416, 4.592388880995772, 0, 6000, 8, 6, 20, 0]
  - [61, 24.049038714672516, 1.4530384346602196, 4.132050207342441, 0, 6100, 8, 6, 20, 0]
  - [62, 24.049038714672516, 3.4007846631006613, 5.217126939342467, 0, 6200, 11, 6, 20, 0]
  - [63, 24.049038714672516, 2.444669099434257, 4.9301443404443415, 0, 6300, 8, 6, 20, 0]
  - [64, 24.049038714672516, 3.021767264023087, 4.963709558465198, 0, 6400, 6, 6, 20.01, 0.01]
  - [65, 24.049038714672516, 2.4172615490895795, 4.708155376049143, 0, 6500, 7, 6, 20, 0]
  - [66, 24.049038714672516, 2.1613421967537105, 4.576368223849638, 0, 6600, 5, 6, 20, 0]
  - [67, 24.049038714672516, 1.9202738304695361, 4.524965233579325, 0, 6700, 7, 6, 20, 0]
  - [68, 24.049038714672516, 1.8919872601799324, 4.471201315330546, 0, 6800, 6, 6, 20, 0]
  - [69, 24.372861612698003, 1.7425362338548773, 4.587936211206803, 0, 6906, 6, 6, 20, 0]
  - [70, 24.372861612698003, 1.8169678342749034, 4.088107968594168, 0, 7000, 4, 6, 20, 0]
  - [71, 24.372861612698003, 1.8771093752740662, 4.506796916261589, 0, 7100, 6, 6, 20, 0]
  - [72, 24.372861612698003, 1.5700653626814645, 4.018669327175067, 0, 7200, 4, 6, 20.01, 0.01]
  - [73, 24.372861612698003, 1.7964902306596564, 4.171627249911126, 0, 7300, 8, 6, 20, 0]
  - [74, 24.372861612698003, 1.7906888566403238, 4.213189188517404, 0, 7400, 8, 6, 20, 0]
  - [75, 24.372861612698003, 2.128606783062059, 4.95264303885142, 0, 7500, 9, 6, 20, 0]
  - [76, 24.372861612698003, 2.6782361670617325, 5.904012730624929, 0, 7600, 8, 6, 20, 0]
  - [77, 24.372861612698003, 3.2147916485632964, 6.103826056723841, 0, 7700, 9, 6, 20, 0]
  - [78, 24.372861612698003, 2.137727315177529, 4.99871865103357, 0, 7800, 8, 6, 20, 0]
  - [79, 24.372861612698003, 2.0484036417219778, 4.171241571694207, 0, 7900, 8, 6, 20, 0]
  - [80, 24.372861612698003, 1.833931759991991, 4.108346447555017, 0, 8000, 8, 6, 20, 0]
  - [81, 24.372861612698003, 1.736922496939277, 4.046214268523756, 0, 8100, 5, 6, 20, 0]
  - [82, 24.372861612698003, 1.8307117585562498, 4.590165852482633, 0, 8200, 9, 6, 20, 0]
  - [83, 24.372861612698003, 1.8146016059685752, 4.478047601805897, 0, 8300, 8, 6, 20, 0]
  - [84, 24.372861612698003, 1.9991686621613938, 4.067276543695445, 0, 8400, 9, 6, 20, 0]
  - [85, 24.372861612698003, 2.144272339016171, 4.601927624150671, 0, 8500, 10, 6, 20, 0]
  - [86, 24.372861612698003, 2.4809339266069133, 5.389453181339973, 0, 8600, 10, 6, 20, 0]
  - [87, 24.372861612698003, 1.8162108442352363, 4.320422776670296, 0, 8700, 7, 6, 20.01, 0.01]
  - [88, 24.372861612698003, 1.8601933448206538, 4.131484784217548, 0, 8800, 9, 6, 20, 0]
  - [89, 24.372861612698003, 1.8785030466591652, 4.032422861531666, 0, 8900, 9, 6, 20, 0]
  - [90, 24.372861612698003, 1.7095021885102273, 3.8672171344657897, 0, 9000, 8, 6, 20, 0]
  - [91, 24.372861612698003, 1.5856206754204416, 3.8160855404014167, 0, 9100, 6, 6, 20, 0]
  - [92, 24.372861612698003, 2.1478372986461856, 4.039890215777372, 0, 9200, 7, 6, 20, 0]
  - [93, 24.372861612698003, 1.8635638379837334, 3.837359474965648, 0, 9300, 7, 6, 20, 0]
  - [94, 24.372861612698003, 2.6810123829084542, 4.68967559622856, 0, 9400, 8, 6, 20, 0]
  - [95, 24.372861612698003, 2.078935301704899, 4.30137280453395, 0, 9500, 10, 6, 20, 0]
  - [96, 24.372861612698003, 2.1996076875168495, 4.770564473867124, 0, 9600, 9, 6, 20, 0]
  - [97, 24.372861612698003, 3.011253747010057, 5.870776640555598, 0, 9700, 10, 6, 20, 0]
  - [98, 24.372861612698003, 2.3028566279093265, 4.8056549762327885, 0, 9800, 9, 6, 20, 0]
  - [99, 24.372861612698003, 2.321038123616912, 5.096957987254045, 0, 9900, 9, 6, 20, 0]
# checksum 8fd713dfee449f99
