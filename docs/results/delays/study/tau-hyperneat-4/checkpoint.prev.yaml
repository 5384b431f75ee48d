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

rng: 2753071462983928254 16951297461177900176 7622831845172725011 1301027579381253542 10590923216725196663 16965898152201859668 14405703351913121323 8672236168185995758 13412035151533676293 9494218584423240689 8973041673275910993 2939978125340562906 16138583674129526964 2165435491050960206 2727895436428405902 330287977804356467 5217343413515643966 15630236479783377938 14377419013364536707 16144047763171348292 15010863402379798417 16303773530843487544 7295155230482199800 2435921844050746653 6605048026104691844 14316640973997815366 1450848795439752620 2018584880936071118 554935822429929493 12298157496250416370 13375012938042424876 2491948110039227609 11448325738866614859 6675733431577713775 16551517570583563704 6253407641612925606 9136358390846285616 4110020518921986800 9770858881265163415 11987658268586021849 12286486701573379558 14284228200932127467 10652905326818154624 14757852468758421423 13378361551123920503 383748048917046333 6028753365094784625 14240049384076210004 8533175010134985756 3476790681676768589 736307767017320386 5643369698561760805 16492295690931870581 2953440425194572988 13301080970968858144 17934737921809684524 7356506730901664118 4806487361168044011 17471151391033285181 16135119434099608632 14637844683915764236 8438596626053701577 10910928747526609216 17837384451350376828 3222262541142741208 17594763078382542475 3536706171503873432 18095624046940381844 1671195943483356585 17843389559296849409 7066154304724682404 5523130343145888002 4230752233501801452 11896942603414730504 10357358704316811933 11680620574083735418 813261121704844463 14755910309111879040 14395953260906967398 8921714710648386782 11355241144238894650 8044772619474701885 15159690666740729399 5195977444416366170 10091945859451972585 16265800618872262732 6095539133015153899 18047457669115472773 12912339783350889493 5266063175973672187 18183320441581346478 4372499480951904354 7969659391842326546 1276159186895732951 7039101321450924207 5318564210197253195 589835660339706423 10296429816205681676 17913284167393549545 17185527982888620829 2314094029823826739 4377434397068122345 9917646417394517742 2876548300484525053 9311221218681872373 18112430647411210740 4517744250968251297 6762923688999201003 10813380113377682207 570355515676023635 12776400020185924782 17918900593190522851 2392154331620194826 10638476432975432832 15508086414990258179 2261517476172976518 14961797019336486189 14254567473725419162 13167970919514995401 8088116896817442135 6793114468428123717 14233895240077189398 18080033731065649685 14044815871460094987 3774019045881186191 12300692295438076509 2793027026426577223 9813524682824998152 12762815249356378181 9571545700518343612 17001060706268210672 13452544923992289378 17461522375568959409 3371537366964018740 14944253145698264488 3780516858912822448 3665774343001288336 10027776904769518416 17928553590514730069 11868727878725938183 2594610950186226679 11972476950391187541 13636212947140033099 1661115744835094924 4308432508229524881 2504314123644362161 1790802890604859789 706949888702602883 6281569425388869452 6655687374318062700 13435452629181074067 10795963755423073485 15635041153946257678 11742816229540098944 10666167219531563907 12219948255479175695 17705245166946421268 7462951433040637833 496132513818700546 4625330700584634492 7685539390475356890 9847111424409844011 2663419583379113755 16118474651453642324 2122083348817576375 5455564179406588062 16434295054221910110 13045376116459556781 7211521671751124942 1980525325350438072 15465855715054961618 952358337696037676 2929162124329386572 7095307982519301450 12150921470461457168 902187952784563154 298864767582348867 14505356984004964216 7396680228928902374 8074387861025815638 817243328960385211 5744531792522526417 9276337608302057075 18279001060530301776 11187201526753444004 14687959914839055418 17286467995976500327 2980010613735708016 11155193400617520240 11307263464542421816 3086328842600895662 9736610435681015411 13589629509702807786 9551349629088887844 7368873323612441138 2831514798648221360 2870655318868999533 17370818903310831067 14984874186077236168 2260779669522692256 966628561677874795 431149035176111655 18400013105660585793 9323153725517117876 17650031918470870904 10901833087157281348 6157974418163257648 13404706283174154157 16444127175131798196 12391570646870824290 9509575521984232181 8368539632142913678 17097764049273471678 11284164426444730186 2287449870670173118 6691480203416697682 15553281969420189927 9410234526441600689 6903442601572353605 2760157634983193996 13537919581085785452 2728877450989653571 14623409310460184389 15751727729092638208 994165970361548799 5596669698853194817 14060101362827855430 9912193768296261219 6948282320511276550 18357657263161940670 7564662764438402329 15696870121489178122 17820662477283530827 17817162605717629188 15129079668318308079 9636987620993659170 15756048691616424931 11541741848704910320 14753044263519750724 12830397622423035182 6619024663148947329 6926090672585927101 17150543138691530699 3377279321922199429 9023287681850381280 15958228483969204609 529658667679937037 15895382708375530684 217095569243783209 8033023601383732996 3614573868095168686 11986447561070830198 13832231454928981695 17573133339935788224 4025859760345896991 17086519262583052527 2978009286571772580 9274361912523039709 2370251990070032412 2124851343542831566 3592551068410706883 13950573108241824598 7147353334434138263 4150000275909458068 3488899095649557037 15639973864979524823 2215019858150069216 169148129499358348 8999596162696149674 480707968586283586 15754528048676579810 11845823369360320483 14356110063175687402 10405526526067493744 4205864882748999311 13372585167001825965 12195381158543596677 11512062478003632201 11072787297060374310 5663109060160085669 11128357877484698374 15547092428245519957 15934801658572574436 5731936839326214837 18186734699591599308 7991383456639697272 14791789195756533795 3540379111347220035 17313607580117300096 9801519822414421725 3612080083411582432 11213392938074021631 18201458036056609327 7746856283549580206 18233454408879758346 6132894059982278012 14570265927009993200 17709422412824805328 11270305665892242294 15344248330170245531 2399455791845844434 14846380339702914521 8249895428037817827 17592411683939084801 6248285642960041748 2213505487526313782 8650157689559533293 13771437170947764917 2608615207072603505 6154488609544898643 9276580098560227232 16969481129546194640 191
next_genome_id: 10000
next_species_id: 169
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 15, 32], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 14, 30], [9, 7, 21], [10, 6, 23], [11, 7, 25], [12, 8, 27], [13, 5, 29], [14, 5, 31], [15, 6, 33]]
  splits: [[0, 6, 15], [1, 6, 10], [1, 7, 9], [2, 7, 11], [3, 5, 13], [3, 8, 12], [4, 5, 14]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19692350201947337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7747614090321284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084685512582357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5313796921834628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.72862732252565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4968263394399397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5878382361646386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2800315281595207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.864579785560528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1121063289473452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10365673576963341, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.316077561139567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6531969296201847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7427287244794346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.773353005644449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9362943215173887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.094840609403983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8161700029637217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.830488904740029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3089582921797978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0593791755748572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12222430020931707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9458615526950973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07075675959443295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084685512582357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15601120284126346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5787896038714582, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35539232329968096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.629698371565175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.828464790732067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5893961348194579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3278468345462309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084685512582357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.369096190461386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6008269511124134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0503303016567578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.054094538468247244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5973594177827176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5824029816208788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0764866733938736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1847534956157886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6911138693706516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4176182300632494, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6731188690344032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1043764094455994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914808041735566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8094955202144886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5866656499131324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5775747072262654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9908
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1954178169885648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6444326251931389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.017351099125455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2160324707912493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2432533993688333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.125186029541564, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.001819623485805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14961918525179363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0434891680750353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3724320960278926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084685512582357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6865464440368392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8818826062832148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4078339910394635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3102388709312729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.773353005644449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08816572415277268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5386743072763445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0943621698444679, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6620415880795454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0336279721086896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2476856300670116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.022890384489500537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6933839214950949, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.030309599828884648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.269105512140735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7301683426128163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4939783924573136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9445324550024361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9242687150275322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0033669460010630203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5721449925433797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6982597730629236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.214944875906795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.773353005644449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31432875246217284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6614208461992314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2870479701556672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.730962488350873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7212538643993267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46987927504697735, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6911138693706516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0973717175112812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8035483538417844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2986400629091006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6620415880795454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2027203038004957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.193208096940136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.005619721554174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5198487869679211, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2597934204022057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.214944875906795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.773353005644449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6286971160939215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27700448505024045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.143384548008463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1513466959845395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5022484283662867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0973717175112812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.685188150710881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4059731624270193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084685512582357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06740715035150147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.069517026356965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8162458767221508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666179200992798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9013576347222801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2716415095615373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7955214314085124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6620415880795454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1573075106324193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2800008019947142, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.214944875906795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1640020537644615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3023321697754113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084685512582357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2097812814463764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9635795648376035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4406431959912547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3987567616976898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084685512582357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4403523036683918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.773353005644449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.71976474142913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6286971160939215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.163359365971572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9609956768622299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6764049269738837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0973717175112812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9867358798980886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5424099593414747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9609956768622299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6732274403815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41238075048084616, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0973717175112812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2472447630570254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1563333861096643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1828068218755325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4418265015445446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1827807680673437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.730268194578513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1614795700134657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0074772203303897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0227362272462739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7135222983910552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9609956768622299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9392923772458728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0973717175112812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7312627444040454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8461921613772365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9020445530995534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084685512582357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.353393776697834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2421935697259396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.661008262208048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5241358945782673, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9321131807919588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19718804880923768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1165359480788677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3000916793276813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3675457276772005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.311110858897947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.773353005644449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8925054202826317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2213355728331257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6286971160939215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9609956768622299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6660243903660279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7693552366049474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7887642525541885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3818534245679551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8652019997389073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8143918625262504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.74694334125692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.060798021783315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.532727548025019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.238595167224233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.384545220481103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3557401660318634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3054714615619494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8466338436277542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3911446305161256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.154764093072452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6620415880795454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5729493814229727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9661004232008685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.773353005644449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6286971160939215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4544648133984308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0206626594859807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9609956768622299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7085191749579236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3627013599585678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0973717175112812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1622743050723319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9445512532166325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5574132699705348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1787452600383688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6954185833911669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9980833156999867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2975620670430221, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7322847899568037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.146026871724174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5661727434100174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9530567353885728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9016899704131274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.420718734482512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25292940609060877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9894182214857928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3019662314445208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.368070078259534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6126069423591898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4311472854370593, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6141553359321084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4513670243922365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08183998989424063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4179082832287926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9815828934044435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3484810586622387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.794212222384951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7029784680333903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6566312797685745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.244072984084947, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.1494444223472255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8133396346948614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4905267974442944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22849844926710228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6763318076150087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.026206314490882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5783752342444599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2530381735027754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9694431186297886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0242754107225194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10844242008978244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.461081454301384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6698509497479102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1028984640100081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7656937307468774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3794379070855967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4936419066608553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9111587870311195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.89981972944541, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2167813523689424, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.214944875906795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9500180643181794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6286971160939215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25494624025292245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9609956768622299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2824694837494968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0973717175112812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6546808143433398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.018885266299220715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6286971160939215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6586044807285598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9605730334539384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.040313085017098, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1022987940885445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1277710203403812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.322628638189563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.944117499585614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.493164145731114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2671122272425708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.248669113731824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.005093247165571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3155054489319056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6620415880795454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1662683410711905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5689829333895893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2806055713967615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6911138693706516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.223228664447543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5276832628603632, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0523288751284072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8046514914706862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329848746659631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8331286648060414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08868902315381022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6451934255625575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.590185012210958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5985804134486394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07669153017373276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.171534239014579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5522905139136873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1054899250432668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1280808465436343, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1872260734088653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1071197044553478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7773952960500179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8307896994660029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.520895105735027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05375374599236993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.049898199992821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.763437210533863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5802320728262198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5628431166590908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8269842543128654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16431398103553096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9634728419429364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3561685507637113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41857854680264606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.024404826806820046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7509142116535783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.571485839056496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3236974845282181, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1106783420706492, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.998431313492954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.070210366945245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4061534870386134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4083948247692708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.130029009752636, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.379272599149281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32834425183435273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.865260712442897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.238408971386728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8214969675353685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5845718376051856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.093755656876718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7049014604005732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.134397744821565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0995776440587872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04529800795048888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2508417355058017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.245542773795675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9243851328106212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.897878897152814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5845718376051856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.093755656876718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15414847911260987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7049014604005732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.134397744821565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8894004742360804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.387326792746991, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.766858594658717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5649546125409415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4177104277378889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18661462359923836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.315097719401549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5070503798222126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.435431308212182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3618732657210693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.843873044953618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32834425183435273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.897878897152814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5845718376051856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8200385025162897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.478879791159545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2593624650396308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7049014604005732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3076620934150482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.022243195432367, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17280643377758853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.103084170683332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6402418005729358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.045239981498243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13816650130382102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.1669275423582315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8362619323849587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.514969030231164, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9909817464340271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7544477203627464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24760294020832774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19681700574260486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.580575369098301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.143924840425895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5042914689831224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7049014604005732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.134397744821565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8894004742360804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.09195299625704, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8961885374269583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.678812260906722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.305671650284236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46520568019523756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.695133050084824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8784858835327665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5918873922621999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.519118273543076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.093755656876718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7159746574331476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6206840486364871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7049014604005732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.134397744821565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8894004742360804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3856567112813779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39111604136270883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0330493994897352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1583462123905352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8632457200193531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.440385776113081, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5173845486099586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.429271351678497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5072232494912416, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8327106962441461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.533878050811696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9871618917467125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.670581227116009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2038033408174296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7068263217669104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2709778267866674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3537533233931986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5280375370578854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6990621571068498, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3881847544166377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9590950986864857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7276037921066522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.977486538685664, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4035473308234845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4128875926271545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.698783220037755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3602204719981943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3818590549012164, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6415515118585422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5207798289417367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4517291049740564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8092022739107982, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9013075481595927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9855149475130648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3296893825483996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5593713296913438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7876211414775497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.878541067438347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9988422777580634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.57962604151755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1488374564983577, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2823096165754222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38447227237418957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6316892637256468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5113417881361784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8803483932514095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.975436461258684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.69553470983753, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4749673246018017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.019143562523076252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5741637456226902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8052864681210086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3197386842341524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63198012600464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5178325208224528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3933859034994127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6553953844148497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2791649087072368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22610925536954657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3779691137353725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5444149129872162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8654329158755438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1455104918917405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7064786947498278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23792738449962167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597987411275445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4352391807216567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6845953774089695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.0555631933990717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7167544670857278, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.134397744821565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.254476093052653, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8741940425437933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9025588771855881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.196172345668647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.613814221690053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9719786279133111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7549277578584095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0914359753729506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4064588971126326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5591151962979408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.297546381560388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.810233379954662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.591094182395024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3769226295985657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.366025129382916, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2379869892215287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5862562085192935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7369985190692434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9008511253180118, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7144913735769602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6439484203720331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.066867985138024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7436411192082847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9909817464340271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.379272599149281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.919907912658624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.499989876847436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6677919399018384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.825235608425639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9338686671448495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.245540771961897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4156674759104265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.134397744821565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9468471434426963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8835762573247685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8561614199756153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.167531796106659, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0274862798800242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4285116024682039, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6062259055441293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.3115500827242688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6805498254357754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7069951162922388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6287011711439732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9214643316729618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9935855976126131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1002773855639116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2979339810934653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4373755585766417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004218735225765213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0909620257556707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49090067199736104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7496566644105298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3117846013763317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.077406606927846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7641451623616091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0719199339719592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.358853602253136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8839044984795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24977573103109818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5581097154505472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.786747455847285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8453628806956677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1718210079703666, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6491621493034843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5798316876859266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6030354886635336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32834425183435273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.373677058066975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6872699529229583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9723063765927455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1750199767096452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.445310195865513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1542076108226125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5845718376051856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7771715165437882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7913495283253211, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8472441203409341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.625982153411268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.134397744821565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4512521489915384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2422626615210732, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0692163410834636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0634890377271247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41079521922111417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.520895105735027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.004154134181520858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6644932994200479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9117286693867992, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.68222368182029, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3625308347076839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.749083447242821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8196320525995038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6621480376400833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.885612598311357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8393197901841978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4139889380875889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.413884282486065, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1953694081818833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3580379140224499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.090022465836683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07077909759933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.519905511142151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.120104867446997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3955398367472265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7555673338042503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8592708820922486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.520895105735027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2220468072542706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0775298332174077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3625308347076839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.749083447242821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3609423503751192, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4444525973700715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.507339157204429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5920291409901208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.698527524708713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.993522767067998, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4017650231334828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7832342742782209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.822127420139454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07077909759933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2242126481384312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.10001973707684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8196320525995038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6239801830668851, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4881233141234222, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2600051501249585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7555673338042503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.413884282486065, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8596289404540394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4863352140653623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.520895105735027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9944845716902431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9177152614110233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6350308659893342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3643598808261417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3579525918649442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.2287423561544175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7426539538765706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9295183222353772, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.507339157204429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36566780989771236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8412220484299984, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4017650231334828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.822127420139454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07077909759933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8852777016543341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6660098425881414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9117286693867992, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2762629369823997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2242126481384312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.162036825618811, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.210342576196812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.942422354469374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5349560300221128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.413884282486065, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8937561557701468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1764045756884167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7403309938393279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22473478331830699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8186159602406649, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28474920342208865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.780036676791546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5770565010303725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3799085018292188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3787347305122877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9978553117946407, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3397938686041728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4863352140653623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8222048337579695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7163372534006286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9177152614110233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6644932994200479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33781856747414657, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5097927228920076, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2242126481384312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.2012461260912, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.507339157204429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7555673338042503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.413884282486065, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4017650231334828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450774497553011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09384688190978631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.520895105735027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07077909759933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.006151662383421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2131040963920392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2330535376198541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0750500262472285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41757591261368154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.388090054410245, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2321630169253406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9460020122321335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6619146700166929, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3465694312809229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07077909759933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.01630456937301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9084559382291537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1520247024629395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3625308347076839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7744338961867784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9807991804517053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.507339157204429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21395616719491825, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1554393722468307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.114630446665131, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4017650231334828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.443214332305905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7832342742782209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20956768308979556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6568536762824824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07077909759933776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4566929993578293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5161501039360152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6644932994200479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7772582969180897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.141200179101887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2242126481384312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.749083447242821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7411271176179675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4609962469785651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.507339157204429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5940998819399954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7555673338042503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.943440897303403, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0715992759091217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2393382816815026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4431832223407466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2959724863878055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5261757679084841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4961568373049456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3300644542767703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048049552287014075, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7711656163694118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0294149054144761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1698668922266928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3071643616857225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.897541415413318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9866960015171733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0473001089405596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46045600074414883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3747619467274128, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1981627709859946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.042084286583298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295180870093281, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6767230463449274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6167920881235862, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27244962799848804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7759981076289484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2393382816815026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9442810925387128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43841930865692136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9200797163398953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9318435181387685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4961568373049456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022983240084481715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3845791626182883, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35653395760181816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7784233179168183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.591140475132992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5261757679084841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4961568373049456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2276262715238646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2867604408742377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5618882829976304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17695070208414476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3619445268269279, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.860178080112325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7606484596906768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14843076987969617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.247669149466181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.355277498202731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2392275894391274, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.000183238974334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7590081758678229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1145805461610383, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.138890520138919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6826100179715964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22788712721960255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.811001992032267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2104603828667987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -5.169731149772764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8693637589109235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.834313525492367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048049552287014075, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.183648386930787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.3821024619124795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3881482652409343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21306736629735185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5769612701830473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.500775311239872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.248314452372431, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5261757679084841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6663895639684922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2867604408742377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19972131144854144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6156792743953268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3845791626182883, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1691746599402233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.748160232821974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3941548654613127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.402506331180321, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7436143073385435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1217537390994552, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3442877080518002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8585582512182883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2867604408742377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.572708042961165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3845791626182883, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0715992759091217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2959724863878055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4811651129155315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9233142760396305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5261757679084841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8647141466766195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5733085380880918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12015858839751942, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2814796915652154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4544302231026237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5976864077430495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4494487279376582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0533621640037014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.729076888950557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.897541415413318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2867604408742377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8389805189181465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3845791626182883, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8681795562759824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.844121329453312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30159108902976856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.867102493072283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.1149186562670503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.413396777583194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44796201343588415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8087648411673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5939808575657803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6568134494110416, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3845791626182883, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5430283382983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09161157557631161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4431832223407466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4038053346338417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.765717726086262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.753561412990173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17416414981178074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.131257770410058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5261757679084841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4961568373049456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1722694361063164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3419485264270854, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.279217349721218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048049552287014075, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0715992759091217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2393382816815026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3528443849776615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4401195697631931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.486275494904051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2959724863878055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1299099710508875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5261757679084841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9361245848834663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2611123023165942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2053174942222635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3300644542767703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29933414934921854, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0715992759091217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8956079790170026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9655838669608405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05151393660401293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9741818879493369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4943660488625063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24105297957630478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6263310645300035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4961568373049456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.274378447640281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.885429550512421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048049552287014075, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0715992759091217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2393382816815026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4431832223407466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2959724863878055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5412031918881097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.462646009297325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1944226611034806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.008276727975200515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4961568373049456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3790177009695121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11060253027604317, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.144061466503537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6325592712565422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3921710919254062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.11899252699862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7693070112946516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.145665174224718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1541230442336811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.975722150055369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.152209661567662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0442510516848853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.300502731469432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5939808575657803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2858496064006766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5604266410642746, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1146636200987765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34114290120815394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6851519209977388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.080555560708032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9070118069690623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.942152668014859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1961493800993392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.176188473339833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5981054439083906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2867604408742377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3300644542767703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3845791626182883, enabled: true}
species:
  - id: 65
    best_fitness: 10
    last_improved: 77
    created: 50
    members: [9906, 9907, 9915, 9923, 9937, 9941]
    representative:
      id: 9868
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1872260734088653, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1071197044553478, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9680810585147045, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8307896994660029, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.520895105735027, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1557259414077884, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0725538518259508, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4616204140646887, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5802320728262198, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.533831457836383, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.5815175251202604, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.591909499369952, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9634728419429364, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3561685507637113, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.41857854680264606, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.48257675882004075, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7509142116535783, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.4726815797569954, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.1548824757111763, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3824005220200268, enabled: true}
  - id: 128
    best_fitness: 9.891440634812973
    last_improved: 97
    created: 83
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9939, 9940]
    representative:
      id: 9800
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.389886586115896, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9098362611585712, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3014206511172076, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.131900513920903, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6112564896325794, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.44963866323615886, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5117089108981134, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1207682264088064, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3430151233379244, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8729985849485028, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.034510961464492, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3523291680482465, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.942637710904437, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.034271273174992, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7064553391725914, enabled: true}
  - id: 139
    best_fitness: 6.399999760337832
    last_improved: 96
    created: 88
    members: [9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968]
    representative:
      id: 9862
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1666917422149392, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3802512006882175, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3606063189412598, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3044881791686596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.571096817533278, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6207337119194563, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1697999705130957, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3134466025702172, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4698810932961903, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.012382014539699, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.014733783332716355, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2131475012745327, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.5845718376051856, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.561966272927107, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5074974609177576, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3743763465266696, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7049014604005732, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.856277983666936, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.7550906623365137, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.022243195432367, enabled: true}
  - id: 156
    best_fitness: 8.393730541818497
    last_improved: 97
    created: 92
    members: [9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981]
    representative:
      id: 9886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8833063050024998, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4817043155321024, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0560076841721693, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.034324097646563856, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.499229945007117, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4866443834344564, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.0850782594943396, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0633451851427456, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7586701202406159, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4963336234633958, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.1955752082501494, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3095970741800569, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5835114610933607, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.898622526464523, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.3009596142680464, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.438870387003813, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.02683167669891, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9623428206226375, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8554051543698025, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.076974578059936, enabled: true}
  - id: 166
    best_fitness: 4.695394749200257
    last_improved: 98
    created: 97
    members: [9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9998, 9999]
    representative:
      id: 9896
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8984991201081216, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.31977440618356245, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.9314098903685295, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.21778654020154814, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.203999694944724, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2773275805597297, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9735498903141573, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8279248799428319, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.25712072825016086, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.8948160952028106, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2088014122945287, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2926255495432669, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -5.092145753848817, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.534163359255293, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5605417529882826, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.2867604408742377, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.7265871383125857, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4764973470932474, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6324021358519294, enabled: true}
  - id: 167
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9938]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6546808143433398, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9950212937329104, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.998949940301409, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4575840502710064, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.5471638305877393, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1522045386551645, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.018885266299220715, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6286971160939215, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.419360963266858, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.887773930926447, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5700911943091467, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.507631270973724, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7517703008772507, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.6356656997606307, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6586044807285598, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9367819614616665, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.8816581855745134, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9605730334539384, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8852353881898671, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.040313085017098, enabled: true}
  - id: 168
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9997]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9537326612675652, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5655923746019492, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.0715992759091217, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2393382816815026, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.4431832223407466, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3032706783378557, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.255086783549853, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2959724863878055, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5412031918881097, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5848066156678893, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.462646009297325, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1944226611034806, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.19220438813812646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.008276727975200515, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4961568373049456, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7251280023779274, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.883296036391686, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.8720743236827255, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3790177009695121, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.11060253027604317, enabled: true}
champion:
  fitness: 10
  generation: 27
  genome:
    id: 2784
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20498806184537433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2028657694955221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9742097215820164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5420688940071895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7001385049091096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.954251898579069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9990428994058116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2782208883071215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44448446994185853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7252935007919051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39579386515689785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46020125099909276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23046653812832746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8496398389003443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.401186851498029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8792252467419237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5888349339945007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7244103220656832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1312807096154032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1038028160942686, enabled: true}
history:
  - [0, 2.8910152262457127, 0.047841719058197354, 0.33856638094353664, 0, 52, 4, 6, 20, 0]
  - [1, 2.8910152262457127, 0.06561115477225336, 0.37942554333537815, 0, 109, 5, 6, 20, 0]
  - [2, 2.8910152262457127, 0.045549191998531746, 0.3010012558620337, 0, 200, 4, 6, 20, 0]
  - [3, 3.2428182941161943, 0.06999208254687361, 0.43375542191560656, 0, 312, 6, 6, 20, 0]
  - [4, 3.2428182941161943, 0.04438663254474948, 0.33422841450145924, 0, 400, 2, 6, 20, 0]
  - [5, 3.2428182941161943, 0.034543971019939654, 0.32300595621239686, 0, 500, 3, 6, 20, 0]
  - [6, 3.2428182941161943, 0.042059942253781096, 0.33401686910978023, 0, 600, 3, 6, 20, 0]
  - [7, 3.2428182941161943, 0.03777805985584834, 0.32392580754172823, 0, 700, 5, 6, 20, 0]
  - [8, 3.2428182941161943, 0.034463777126372476, 0.32257475650716744, 0, 800, 5, 6, 20, 0]
  - [9, 3.2428182941161943, 0.03482147001880908, 0.32249116516961335, 0, 900, 4, 6, 20, 0]
  - [10, 4.367713927769598, 0.07732854687994982, 0.5385041117432297, 0, 1039, 4, 6, 20, 0]
  - [11, 8.601430675686055, 0.1520263058245694, 0.9745933086444878, 0, 1150, 3, 6, 20, 0]
  - [12, 8.601430675686055, 0.24387181174872347, 1.3393066494931998, 0, 1200, 4, 6, 20, 0]
  - [13, 8.601430675686055, 0.10522683508046582, 0.8602581458981208, 0, 1300, 7, 6, 20, 0]
  - [14, 8.483033559696128, 0.6313656835503416, 1.7709942785015407, 0, 1472, 2, 6, 20, 0]
  - [15, 8.483033559696128, 0.8606083221286854, 1.9909463392598743, 0, 1500, 1, 6, 20.01, 0.01]
  - [16, 8.483033559696128, 0.49561042742979255, 1.5839804561629027, 0, 1600, 1, 6, 20, 0]
  - [17, 8.483033559696128, 0.2887158892824673, 1.140761650674518, 0, 1700, 3, 6, 20, 0]
  - [18, 8.483033559696128, 0.12095016916524765, 0.8646756519554711, 0, 1800, 3, 6, 20, 0]
  - [19, 8.483033559696128, 0.23354932817242474, 0.9477142299130485, 0, 1900, 4, 6, 20, 0]
  - [20, 8.483033559696128, 0.3639614831405693, 1.3617251226643, 0, 2000, 1, 6, 20, 0]
  - [21, 8.483033559696128, 0.2777859875212894, 1.0647598891278274, 0, 2100, 2, 6, 20, 0]
  - [22, 8.483033559696128, 0.23594415079899353, 1.1669149958271803, 0, 2200, 3, 6, 20, 0]
  - [23, 8.483033559696128, 0.5308267948212897, 1.6798734446787282, 0, 2306, 2, 6, 20, 0]
  - [24, 8.483033559696128, 0.32663071381918996, 1.4370257151703263, 0, 2400, 3, 6, 20, 0]
  - [25, 8.483033559696128, 0.2985313872509622, 1.090202699158179, 0, 2500, 2, 6, 20, 0]
  - [26, 8.483033559696128, 0.2392884707561323, 0.9775824630539987, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 0.45567462169233147, 1.7630543110054593, 0, 2784, 2, 6, 20, 0]
  - [28, 10, 0.35106697885012045, 1.6497443630789177, 0, 2800, 3, 6, 20, 0]
  - [29, 10, 0.10685116890748562, 0.9966164362852674, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 0.18374539331675901, 1.1123534063153577, 0, 3000, 8, 6, 20, 0]
  - [31, 10, 0.13621324767963475, 1.0017581554801744, 0, 3100, 6, 6, 20.01, 0.01]
  - [32, 10, 0.21164363591488106, 1.2405447052408545, 0, 3200, 3, 6, 20, 0]
  - [33, 10, 0.22520803908034534, 1.2564067849729097, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 0.22666924205272873, 1.2004047052582976, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 0.26431577409747625, 1.2156584875007672, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 0.4648527107314472, 1.8190997835767468, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.4151711315937896, 1.4867606915605833, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 0.6578749153763239, 2.1488011643584337, 0, 3800, 4, 6, 20, 0]
  - [39, 10, 0.49433856862291203, 2.0121512643312123, 0, 3900, 3, 6, 20, 0]
  - [40, 10, 0.3366748330887064, 1.5254317570189675, 0, 4000, 2, 6, 20, 0]
  - [41, 10, 0.22405627096614616, 1.3588495231272466, 0, 4100, 2, 6, 20, 0]
  - [42, 10, 0.3660047495330423, 1.647701511845583, 0, 4216, 4, 6, 20, 0]
  - [43, 10, 0.2360727250635179, 1.3937437842959026, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 0.26373781873991925, 1.3396864047417416, 0, 4400, 3, 6, 20, 0]
  - [45, 10, 0.3049232655454329, 1.12778231257757, 0, 4500, 3, 6, 20, 0]
  - [46, 10, 0.44204346823155466, 1.4046778882822297, 0, 4600, 2, 6, 20.01, 0.01]
  - [47, 10, 0.5365752142763351, 1.6352486213186908, 0, 4700, 3, 6, 20, 0]
  - [48, 10, 0.28963654875079536, 1.494966535622021, 0, 4800, 2, 6, 20, 0]
  - [49, 10, 0.5659561816929293, 1.7840605806863197, 0, 4900, 4, 6, 20, 0]
  - [50, 10, 0.550242917960279, 1.7972401150671165, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 0.47700472648476394, 1.5540347412214663, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 0.3664665950057935, 1.167334898998643, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 0.5058920680249676, 1.622831712957372, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 0.5549686117859989, 1.2758209188307188, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 0.5785389631644711, 1.5755386968156018, 0, 5500, 5, 6, 20, 0]
  - [56, 10, 0.4008908877601919, 1.243967601320305, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 0.707032099121297, 1.7845535692865415, 0, 5700, 11, 6, 20, 0]
  - [58, 10, 0.5873623657231485, 1.600378641709187, 0, 5800, 7, 6, 20.01, 0.01]
  - [59, 10, 0.620983626774948, 1.6935360324903799, 0, 5900, 5, 6, 20, 0]
  - [60, 10, 0.9796241827535696, 2.273490336215824, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 0.5555746318334932, 1.6307152699861578, 0, 6186, 6, 6, 20, 0]
  - [62, 10, 0.7742157798215551, 1.968871852313953, 0, 6237, 4, 6, 20, 0]
  - [63, 10, 0.568746446869918, 1.6076911942868433, 0, 6344, 2, 6, 20, 0]
  - [64, 10, 0.5571570581740518, 1.46741496762267, 0, 6441, 2, 6, 20, 0]
  - [65, 10, 0.5614146822484103, 1.5754701859363454, 0, 6565, 3, 6, 20, 0]
  - [66, 10, 0.583069953702389, 1.6990825649026478, 0, 6649, 4, 6, 20, 0]
  - [67, 10, 0.7898155498090191, 2.011876486735007, 0, 6724, 8, 6, 20, 0]
  - [68, 10, 0.6773696515036808, 1.9522419338869512, 0, 6837, 5, 6, 20, 0]
  - [69, 10, 0.5555401483927889, 1.668959068870202, 0, 6922, 5, 6, 20, 0]
  - [70, 10, 0.7263625624296618, 1.843247156837692, 0, 7016, 5, 6, 20, 0]
  - [71, 10, 0.39650475505438343, 1.5565848934983881, 0, 7155, 5, 6, 20, 0]
  - [72, 10, 0.4674764302466881, 1.4530255125603404, 0, 7223, 4, 6, 20, 0]
  - [73, 10, 0.42508000429662873, 1.6049370500922326, 0, 7323, 6, 6, 20, 0]
  - [74, 10, 0.40630473611731316, 1.4782483972465075, 0, 7454, 7, 6, 20, 0]
  - [75, 10, 0.44464607271702955, 1.5167595674415024, 0, 7556, 8, 6, 20, 0]
  - [76, 10, 0.5996338415062149, 1.8928276092885308, 0, 7641, 9, 6, 20, 0]
  - [77, 10, 0.6105716672294325, 1.9785189664111267, 0, 7746, 4, 6, 20.01, 0.01]
  - [78, 10, 0.5650193294325488, 1.6761366421939288, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 0.7146143618746669, 1.7384851406528763, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 0.46461837775844295, 1.4920307039704612, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 0.5877218729102814, 1.769481923877065, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 0.6960963972599131, 1.9272302298234665, 0, 8227, 9, 6, 20, 0]
  - [83, 10, 0.6535472076174571, 1.9006313389875016, 0, 8308, 11, 6, 20, 0]
  - [84, 10, 0.9625387277614107, 2.038119014195825, 0, 8423, 9, 6, 20, 0]
  - [85, 10, 0.5813714459636073, 1.611808201235991, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 0.7617265008912615, 1.8023117970703344, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 0.9889367295821384, 2.0669747074933866, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 0.9224995745979443, 1.9593056616685012, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 0.9903586238503678, 2.2639682351251853, 0, 8900, 9, 6, 20.01, 0.01]
  - [90, 10, 0.6974539583219438, 1.7603440588161128, 0, 9000, 11, 6, 20.01, 0.01]
  - [91, 10, 0.8660758475916007, 1.9291994277380842, 0, 9100, 16, 6, 20, 0]
  - [92, 10, 1.1620017191772718, 2.2937901923871036, 0, 9200, 14, 6, 20, 0]
  - [93, 10, 0.9457930106841307, 2.3730562750972584, 0, 9300, 11, 6, 20, 0]
  - [94, 10, 1.042095725884314, 2.1943033491881154, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 1.3001590617878938, 2.5094362289496335, 0, 9500, 8, 6, 20, 0]
  - [96, 10, 1.457709047875307, 2.83977282091598, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 1.431049910924847, 2.7482217323522904, 0, 9700, 8, 6, 20, 0]
  - [98, 9.891440634812973, 1.0076145946185435, 2.2695977658531534, 0, 9800, 6, 6, 20, 0]
# checksum fnv1a64 0707a48c5c14c858
