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

rng: 12526526202859847133 11694191765154353169 6234318652889935360 13192164278329651179 18030487334850747320 11370924759098376807 9875503262407762279 12116081318724091186 6990151430686442824 11308521882550562123 12992054691702834716 8278086018221790509 14112414946193666620 12404025230090401665 12122673266125932162 4477628439571027017 15782858194869559983 15070469820756375687 2024409077139170911 15551445654287840046 6943744756043865337 2067718147820745271 1243248638393137019 1042864813360233536 7521054987907241324 4509729164989885549 8367200350073411387 2254631590689547024 2333684553350288902 13505904262759520365 3505005483444586755 16345057536116320867 13869163308458372011 10770175345468542074 3102537600554097585 5637722417861813725 2458867266387413110 8653057631296146614 17111186544173673100 12941099479113214408 5357273573439728342 7638893658195375608 589193854480111623 2178591444917966540 18269965389205045838 4901623614442654626 1167533496237349126 7563127992611732508 9074874028421511182 1954176274405601606 8686094069973400725 14350790770784597564 12630509690050368720 7342561083869587842 4376102468307393783 6891338702313421007 8305548047035647564 11206900782057104228 2476748933160222032 1297694252683130406 6516266557158025805 10110589054754374313 5695400774836750750 5613265216240786488 9689516691373329304 17414441683929746343 13740349182763882466 10087049072044081909 4835227378753335320 18069554473284095536 4109639918492091856 3237611933139104361 3775591674966449598 157525626053946474 3316906965424775505 15306846943661657767 16213434756824814137 1861289025611722312 11376300002369719030 14576712632053067284 16556603128840360883 14893249862159685489 13468433167260334366 575331557504679747 5175852335913541855 5169111982820173425 574607651833716906 14269980533227803371 1678269894767798338 12060947965504872722 2475780503015614748 2345679040926848515 12064326144377749184 3481030270019727210 14888591061840322161 13448778681964083285 3039251384074610952 5646914971313366769 13908459532177083925 16624949950786212965 4893201526303336803 11012208992081238435 4858988720246713376 14646441491046283365 3127335151342623269 17444392782124768038 12124433560601462488 7125925583753520687 4319892321662087080 13676489472635150144 3147974265242367107 2901638128204722117 17690482679850958170 17351401545385840994 12968542000510808323 12114218555995424623 4978541332847493415 7363659325999104891 6398753626827604020 5910194685323976857 535309703011950605 11441874043839847909 288528988427531769 1325841431765573933 5924419945000133615 12010302373374144093 4971394734723439641 13980992395128620921 8515092337799624475 14044531445345777826 16981672354571240957 1275035901654952823 14283835774279039240 14550352741876702630 6417074489291901838 8402416043389325469 11909195682001621806 8145441450533536480 3704642044945725238 7306048689163260035 11927116693422509105 1988580212820093837 3331001960506626662 843779065485257153 5387952001493162773 1468734664812526994 2813404162794493962 3996522883243838685 7138886064367840000 3366927386634793313 15254324002362119881 11236250396070580380 2919613866796802924 16337363941109137198 12487424173885477140 18177893336183600766 263835856059924136 13147433683317044054 17175843093202268578 126648747062887913 16188077540474412734 8914737476947900979 11353643872523879819 1709835444078706555 3242568065319920944 17248475595229764888 6656234808768076260 9592304246264464584 14149584587161247888 2677259950655958171 17653118923330837653 6313166904359653786 2717829576841475149 6143293075493636696 874710053765409123 16914559197684541060 1195428207389529751 4844901955517859130 9117609261631178559 1567705925014974975 5775005302484764938 5640534947228601243 16643437442518481962 4732227882681542035 18070949842725959997 2495142552701157326 13023265703926391655 9401950031466256169 874376506756493583 6233768486007035865 11696320015550471993 11079111339934308649 10088343292675392453 18216463973712692512 3585527960960204510 16986554321971510728 9978329523843993884 15489708474894166668 2030865371172753539 8710090773469715693 4971146044326393284 17133841227522498070 12338468059562880423 13641361568496181396 463639934515308282 17173849579927341718 15101661820315734362 15170087214269825704 9858989481887514979 1514884299474851260 6099472189793843320 8551725326648828120 16060429496714764536 3672181084289439705 1711833208886006288 8902499477301069635 14712016344327189662 8723851510536177889 14510832486440066518 14019153040089811351 754343791961096719 10253479590306669558 2070830016216871089 11085575879167358379 8889748269091787557 5034002373933139842 8090251454676423918 4496952395622287128 11857899656108486268 1652393078190655901 1703280803410541448 12099667839125769632 12275415224747776956 16952307406762025027 11805077909595761977 9933701031062856653 5255683139428017845 9986674663353648301 12152140449623552427 14069050165409571771 4567689168256050128 10425111849674682722 7305965741194887080 10301185668998468170 6613325323107273979 7123084550655387216 3101272772820443896 5581153432653734578 5758192317044555748 8461051977325775196 711249424534664649 6003226273262402303 6143286368177665022 13012990344137280762 4422672555295889514 15830966514924623022 7977654586219816621 5127221095019310475 9507539467040107933 6015323723701437159 5198530746888292045 15140130547655433524 8490584168443845611 4529967803437199073 15051724855577010447 13055845544427923495 1669915311711529352 18313047134031134124 9684048794596986627 9848887603017851337 13896191792287006196 2201521940074304070 14194729757706945384 5597920812739382415 13668721623318629563 501585206769810664 9551621419235326895 15198624242802378328 4534145280817108600 5162096629885073905 10107176010926411020 2144417945065172353 12773426418269103855 1934776030002631387 7432968881082792352 12961504726889775798 6594785251698360579 8130828056813342904 1812259876779781917 16404526523024426555 1592884034358597406 7351695560802020048 7201885262202222607 2682204627099089720 14663100961427809195 17496481897158211617 249338920299549790 16519167467687997319 14259916635078612025 9540775126015115028 2492423688002310259 10892123932960200193 7135725270235338364 18445375963091734859 3709374230213951559 15589121386706644046 11540023613456131071 7426478940691440476 7608495969168010789 10632028395740490006 10658681510490588135 4600867618893943161 62
next_genome_id: 10100
next_species_id: 161
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 5, 23], [11, 7, 25]]
  splits: [[0, 7, 11], [1, 5, 10], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768630844804564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3193712113296752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.790956244345895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9109207757671838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0053567095048206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3177096262330172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8699264881893858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08337494521544953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6341741405927975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9194717521420779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06389261278089134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5299166763613345, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8673207893966526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1240595733546095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3041360433457387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0944835839064466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6113240536188695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8735157487660693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3193712113296752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4217353743533287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.418273453113311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8914302264495779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1699658074412862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9503911937060967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768630844804564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0533993993214217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16164647090016993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8767905713542816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27441594853842943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8029608878586518, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9525136274234028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.524018636505551, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03330831447726322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1240595733546095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5513408803156962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0944835839064466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4977203625359932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6498919569161883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5518153489468542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9067162085087815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1655624453483343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08834669028907252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.121848779190741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7650537190568034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20513752420926523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1699658074412862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03330831447726322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.917960131293885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5513408803156962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0944835839064466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1094416816786763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16390126562172186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6498919569161883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5924173853227994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8765036855482704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47286395760320626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1547754652369655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14197191660539638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7650537190568034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20513752420926523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1699658074412862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5177866761872937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7927222837461678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0053567095048206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8279997822675671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3263459142619167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25581413327224717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8699264881893858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0024873311095411355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8767905713542816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1197831632233144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8029608878586518, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8539728560746214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3424337662528641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.527321204587899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03330831447726322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1064172861667685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0053567095048206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4977203625359932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.205465111005176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5518153489468542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8699264881893858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44784734111370156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0579160423001695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.121848779190741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1215578580570247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.410178498280325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1635092128025943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20513752420926523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11520097941728115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3594993945969467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.076657644838115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0053567095048206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2421533282366788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7719512579858601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8699264881893858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8767905713542816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7183286173841965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9423727898568132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0561931337206143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08451032910437095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5681603183565345, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8356700163752695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7726930097416387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3201957579198487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9570845701926363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768630844804564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3193712113296752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.482876337149455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4562214812615432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32839671147441174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1455274087038823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768630844804564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3193712113296752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16162482420702645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5565523400491799, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.685041573838672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2478133427621786, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03330831447726322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1240595733546095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5513408803156962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0944835839064466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3128957723928145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7121899183474705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20513752420926523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08451032910437095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0640776867466108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3237297183565904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5513408803156962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.302434646725982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4977203625359932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4773365255011167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6498919569161883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5518153489468542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768630844804564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4250642942393508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.009042469574936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3224338634046433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2543172426906364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7650537190568034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43305145647722354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.790956244345895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4830321101609318, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0252566070566305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7944214110683732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47380471787266226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.331364931917003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5366600616278379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6924184008837249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45099407185554896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29006197032570913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339226370583119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7025341618742322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05271657298809196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3788463671756297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3265349131892306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5879633289759416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3681849623258411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397267021068703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0255287147777823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5799106575983264, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20685214654706763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.018106645514960773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5103185664662648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5120419465637702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8951315752806095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4725838576251314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.331364931917003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.620373638070804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6924184008837249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4464815254705824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25827189201627077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4485838671422986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05271657298809196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.165051677382895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7000074197572934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5879633289759416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3681849623258411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7929030107495239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397267021068703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9234758294403718, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5799106575983264, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8802442494197678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06235134882699778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2962464683495836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3616804150225524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05047473056902152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0252566070566305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.757607394882921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43684026956387056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47380471787266226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4204917306113702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1776639104450615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2111559613199026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6924184008837249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45099407185554896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13638179237893727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25827189201627077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.280528167614081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05271657298809196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0652739376361366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7000074197572934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8105972621440138, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3681849623258411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397267021068703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0255287147777823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5799106575983264, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6987283462972174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45099407185554896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8152195798363026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5071001717400642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4485838671422986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7944214110683732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16725548222842132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5879633289759416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8217005427747998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397267021068703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.051331085836225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0255287147777823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.644942189756201, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.033431004561389865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3876213840438941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6997627032945994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0252566070566305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.002399072047585493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7944214110683732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7212983913978084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09870210363630505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47380471787266226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.331364931917003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.67679253128157, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2111559613199026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6924184008837249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45099407185554896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5598557979478842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25827189201627077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2458851641737838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09061873672682852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5085790142048001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05271657298809196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0652739376361366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1648328953354058, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0954564021392687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5305231204476263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397267021068703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7040176118986206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5799106575983264, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2577559499509454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8099593797400866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5680966777643652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0252566070566305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7944214110683732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47380471787266226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9740899689336099, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.331364931917003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0005686078844437947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.669520175127657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8320856317779532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07466521078062904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8240201463806642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.974944188834583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9416146891584942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3681849623258411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7890539984237026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47380471787266226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.986359347538972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1284098424518867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5799106575983264, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.886077715893122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6924184008837249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45099407185554896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18306015441935425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4485838671422986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6746319922110106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0652739376361366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7000074197572934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5879633289759416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3681849623258411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.128454891112475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397267021068703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40623278608023305, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7050378800750012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5799106575983264, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2111559613199026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6924184008837249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45099407185554896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25827189201627077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.587238566320046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05271657298809196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0652739376361366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7000074197572934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5567022102512313, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3681849623258411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08856431327124104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397267021068703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4702098564251527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.08454249538238, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.123450273545385, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0446563310875827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06605947594024913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23640052791428734, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5180357551194968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1388190579195108, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1512595563534567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.589546122642076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8150672422840795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2536036082726043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6905871589847643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7926276257451828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5922662558418856, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8123640674804021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18991827781285947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6934032745972173, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.302300014717403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18496636542945832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.749774395047345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.334030365723529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3090299260625047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028450228846766956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6669415091544009, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7314443041488778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0471035824917414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29194742307721105, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2164107363447867, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4761556396243034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3118771377596499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028450228846766956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.94975564223098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8306998424612604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0471035824917414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8703997230916607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06605947594024913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7140877539101848, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.083065007248249, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2266043573110432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4956203068907907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.870043446040754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41990604825217964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0446563310875827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.185802581296277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4488397989459545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.339522478457594, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9229301963771621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24016387302746067, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46440808051174637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.249644161268592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.619810462687387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1006811935404435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9734766467394351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0629245876872944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2696571565640813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.603851673702252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5449584949064552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23640052791428734, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177752876195357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9427472121032803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2839622772793806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9229075978894736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2482341612029906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19747426753725725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13255333495295596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3540320348406556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.376142247494593, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06605947594024913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26248978655531574, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5180357551194968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.901617164644577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8714177414052147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2639883721901477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7445683234352583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4581262665825012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4007787644283263, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6934032745972173, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1350298067206688, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9444389710024814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5017024010379163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19747426753725725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8366632000976606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8306998424612604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4190384407629144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0471035824917414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2460781762573291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8950040890217497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2258903371659753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.543475225599841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3324243575740233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8847919632017813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4675099434132706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5392467621757777, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5180357551194968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.713185405337043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2536036082726043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.381612761782463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19747426753725725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0835153105728648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5162331319290664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22621502351457815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8128829828772941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5180357551194968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04137655430040077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.025647642730996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4367786240939113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.990106538444367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1923718425769876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3202467240664142, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7568809335825142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2582063660420126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6188844892815586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19747426753725725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9117577177439815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8306998424612604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06157216637969565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0002296707207427029, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.039845957441694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9436293331644103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5823298959209091, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0648850426467567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.683519367196918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9904468187668456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3951248896242905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9638838684097475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4225587218044318, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7804334844761106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0631314346482523, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1165939846661637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6692371344127115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5399594710109366, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.691332328110224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.554794412588886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6466932947316275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5118931473434305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0825348277417006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7375514960087948, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8728082050495893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7891648585626281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0451497496877407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.039845957441694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7864411879181006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7922780921554418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1865458530892876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6798752838329776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9028223016409251, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4804461039417953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4616589270522615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04797422894433617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8322966867718997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.039845957441694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7670226545956536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4803483283318521, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.723565844496669, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871443461199708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9806425952616994, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.046389964827521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8322966867718997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6489469226347606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9992039520656308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6775658261578899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1165939846661637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5170868501364991, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6692371344127115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871443461199708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0136656621050792, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8099962603784545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37865566595058087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0348934067780173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1578346854635524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8322966867718997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1288077840677206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7343057986399375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0926559113371016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1165939846661637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6692371344127115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871443461199708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1182154071738746, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8991290568813963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7264099693769173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8510051526353496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7488744506375753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7734374118832232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6489469226347606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3110210111731568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7170696482129858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1165939846661637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6692371344127115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871443461199708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1182154071738746, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3767028948443769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5110694308327228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111794985184089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.089974336422095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8345339921351791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.951830647720478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5890914817610965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.050239355380246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33349944717637436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3370700650596494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2398276093967564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2412039675792823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11863041685343534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03345899172033173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5312899647641027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8112471115766873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1961877376392294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2483305050477818, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7518725359340693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.7790425212555085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4943779841177958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8385960354631368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12864011748434978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1542632934757484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34499064936812734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6547675253790168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.125233773745968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3767028948443769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.011993709065911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0021561911004880085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4996712107210367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3384772033324157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.465918510722502, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8772368512163067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09543809512323198, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.089974336422095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7863229123747604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0603258138329061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6858981875260846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7938285858709473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2912841493619125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2408718054932033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9492750069000622, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7255424359830738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5809346481682476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3471020285161712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8870804537381707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4786453333753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1947912775713148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.595809164328923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6753051237492371, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2398276093967564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4883194121349309, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6492350645294807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03345899172033173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5312899647641027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8112471115766873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5077139411762102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5110694308327228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48968670477056775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.089974336422095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7149417049135827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4760281988818038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6858981875260846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5747597132064879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3767028948443769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5643164016598742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8112471115766873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5077139411762102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9876356799334813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3150373848273836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.089974336422095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2710976227559885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5890914817610965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6866732008253054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6858981875260846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49356990739857853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31177613625289524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11863041685343534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5334933593493767, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0003893697577297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5312899647641027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1828794677540615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8112471115766873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5077139411762102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0809488155967435, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5110694308327228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111794985184089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.089974336422095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7889401177207279, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.04229754978244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2482256283886604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9092140268787852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2398276093967564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3806406700154321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3767028948443769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7413416960011427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5312899647641027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8112471115766873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5077139411762102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5676960440090522, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2001779081714431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45012217057974313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.089974336422095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3939978076900106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6858981875260846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31177613625289524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11863041685343534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03345899172033173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.507723001713437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5625613408176323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.577066755030355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9720214410900483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5110694308327228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111794985184089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.089974336422095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.429546677988301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5890914817610965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6866732008253054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15938188185132868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.005957141028732, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2398276093967564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4870624136297545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11863041685343534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03345899172033173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6106187081645086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.569873775515462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5077139411762102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4173522260681689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8188391999407074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.011703503105474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557359028768778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6858981875260846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3248390691751162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03345899172033173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7694757778807011, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.206381078404095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5077139411762102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6753746732213132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8421341770423982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.597630203521214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17457393075585448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345131648240019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7461726566658733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5377329273440657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5110694308327228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8939712401828026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6866732008253054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2398276093967564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5138384960002764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11863041685343534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03345899172033173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7920379995258198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07640439329097487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37670451980233266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.411121253833964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.007515810184909544, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5882724089479632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6885836283918625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.898431751869632, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.588561168781455, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5232856987443736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0479336720630372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5890914817610965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6858981875260846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4032447501873787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03345899172033173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.207333481569981, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5312899647641027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8960471393539791, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2149589549967061, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18981658394988465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.020174772772969807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2410478666613716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7916542388476908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.048430937151967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.232888845636119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08256327598793656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6331558251967105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4359691308765635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.806212455424389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3292048017026781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8773240056040272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.287927715703945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.445032477452619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.484631002634336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11035798386143823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3185274522492493, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.837105505014887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0607030927986003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6377282369076906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.415775480105606, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9251483613172589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9053016983188593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3809480678647896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.232888845636119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1257091912208576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7023625993867144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2575310868869174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9936338227612247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5314613353363908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8482899506909112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6089143043045027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08256327598793656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0023326057286274238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18981658394988465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7524568627997716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8136472293759875, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3666452919989336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.263615960673871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8261572054286008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.232888845636119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16888680354006252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6331558251967105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7469214967579348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8764792684241144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36583462361330965, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23919884191530094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9056833537554309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5016011769122994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2238697638341254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.494857785147589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11035798386143823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.244358353374868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7016537460994279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17410121815806653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7811899670042017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.415775480105606, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8826337135171411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6379386430396468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7002204042355133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08256327598793656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4862537313469246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.806212455424389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12495711820629793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.580776664041402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4278322807311101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4987830156626212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1063084316275632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11125500407618599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.074900006931923, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0054544932976841876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9936338227612247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22312802028905498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2410478666613716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2559576794663925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0359555199830743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.048430937151967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.232888845636119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7430796931531738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.552731014228329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40336826823214633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2190122151791796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5729101976808693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09597999914002753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.064713988013243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05039011136317295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5135224747693926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4766393413234285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6891123310804514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.129984182077861, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07736497691788058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.178731921343931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07932593593655732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5674615824985936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.000649939118871623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9345915965763611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3878528764423852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7071710110485757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254365120750803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5170356968832313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6241500623279261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0825675880460683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34546939449043634, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6222350784042139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38803703270071843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07736497691788058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0184063874362526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07932593593655732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5674615824985936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.000649939118871623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.987659502905984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3878528764423852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6884006054630971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8398820835792676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7613289218773982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9299449377876217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3182088631479565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6241500623279261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.086847977601318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5050312611883301, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6891123310804514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38803703270071843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07736497691788058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4673857240844015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18974725254070732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5674615824985936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.000649939118871623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9154420705877715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3878528764423852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8084427609540595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254365120750803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9392191555234612, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.155559653425419, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0825675880460683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26343447628798144, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6891123310804514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38803703270071843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07736497691788058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4673857240844015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07932593593655732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5674615824985936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4023009960999087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6326737631448848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.987659502905984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8780521183889725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7071710110485757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.136708610729421, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9299449377876217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9677543707069494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0825675880460683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26343447628798144, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6891123310804514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38803703270071843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07736497691788058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.161337506899521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07932593593655732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5674615824985936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.000649939118871623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.987659502905984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3878528764423852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6325243282184323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254365120750803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9299449377876217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6241500623279261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0825675880460683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1307843651241238, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6891123310804514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38803703270071843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07736497691788058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4673857240844015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13138051991615257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6196124919728256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09182794215475781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.987659502905984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3878528764423852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9903292721266772, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6563643950811422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0979083611741123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.352276271682916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24447212290420062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6241500623279261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1932285814124328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26343447628798144, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1858706645871322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.807838161286913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.005205184280478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4466605158899044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3224409637705646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8698904081020412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8571270129547702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31000369541871564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2944189205560748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8781487573345292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0547753415337695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8492467922909355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4340739802446483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03385853709855552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38158164843452996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.193706334975196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16189506237249063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.262952935982572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7919203745227299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14276284924419214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1858706645871322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7811670076721375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.479648425706858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.807838161286913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.005205184280478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6225992519793813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3224409637705646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5580461073948199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6750761143637651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4543948175277051, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1459363639097213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2650556397253983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8571270129547702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9084941213245662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15656859569194792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5713957852436298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4817731145812987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7727827335585613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4340739802446483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45112506794289076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.497465970550163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44068675150709535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.564019810857213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09899036021392904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.900350918147926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20638729638441983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43434149545839573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.809654606395074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23242065809948234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8226669157892297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.005205184280478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9735634245520146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3224409637705646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8032601923510396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1472108342846083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2060043878911904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20092881059037795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0966078603692978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07830997780938449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.708405248733719, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8940885825334974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.005205184280478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4466605158899044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28720813632243625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4628744469242618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3740084379164546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.869147298049922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.552806561390443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8571270129547702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9084941213245662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.785400103590933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4340739802446483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45112506794289076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.341887452530764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21288355433837736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8917125716203536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.487521774998807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3111232230930878, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04349014350794511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8773479936454391, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1858706645871322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2961611486476675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6292818524180823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.807838161286913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.005205184280478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.564297315636499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3224409637705646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2770513006248816, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7556589708746662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7156176295151669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35045273277697087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8571270129547702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9084941213245662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6891753141410379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3071209042239904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4817731145812987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7727827335585613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4340739802446483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.341887452530764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.809808704956184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8698904081020412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4614668556671255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3151697968440649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9084941213245662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45438490296359624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6108457068674085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8663628265319445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4340739802446483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45112506794289076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4466605158899044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21288355433837736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1485741823706441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1434938787323263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1858706645871322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7873485445347171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.807838161286913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.005205184280478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6194544291299373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4466605158899044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3224409637705646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9559708407041979, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.998854929387508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.314383775654406e-05, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9263760789507893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0486973527274905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5625096047381295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3224409637705646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8698904081020412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2785924679668568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4885240609068857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.458132382074488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.006335596691716849, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5708873676044617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8571270129547702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9167504946565785, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1512732690057015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -7.136924232222401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34878119230357074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1767059808006355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.061210309403967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3820863180355376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9216628981842501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7463019981829833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9109382283780112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6117330228411895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5328833608330197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.886735550229228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32334317696583503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1343389351474515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7303458296795657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06737541254477991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904935076943783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0961715861507373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3256368032333543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0707704528324737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4044014308798747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.031229206356047368, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5328833608330197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -7.88193063950836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32334317696583503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1343389351474515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8397518975207734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904935076943783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8936905892145973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1878411506979791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9253936154996182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4044014308798747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.031229206356047368, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8281447250212406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32334317696583503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1343389351474515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8397518975207734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08596116189226499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6999944881898001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9253936154996182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7696805251357605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.2031264356031524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.031229206356047368, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5328833608330197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5112151817808934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32334317696583503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1343389351474515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8397518975207734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3050632983633106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904935076943783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0540470621391609, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9253936154996182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2351285125571634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4044014308798747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.031229206356047368, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5328833608330197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.689517778932612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7644117763580234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08582029960829396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.061210309403967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.211099692825786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4747766107461857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21042104695291763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1232288377023263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7463019981829833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9109382283780112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4044014308798747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1512732690057015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -7.136924232222401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4709409859005971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1767059808006355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8397518975207734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7341078230646498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.431611058818658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904935076943783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3279493158644433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7950757954085965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8010909749724168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6117330228411895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1674405085976609, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1512732690057015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -7.767122653239856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1325437850977806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2754131278276133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1767059808006355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.135054821467095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0668344831463417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4831475207953915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45153302106889137, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4418454838314957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1401209569174084, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7463019981829833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4874374483985111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4044014308798747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.031229206356047368, enabled: true}
species:
  - id: 106
    best_fitness: 10
    last_improved: 90
    created: 66
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10007, 10008, 10009, 10010, 10011, 10012]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.698478833726886, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.14696468797656242, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.318614894343714, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9692028570224082, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.839420577634094, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.015990528623210543, enabled: true}
  - id: 120
    best_fitness: 8.751348817032994
    last_improved: 87
    created: 74
    members: [10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.22322473853783698, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1923762751791327, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6232170566487016, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7361891047630791, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8737243415812572, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.23066526288777303, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.28942304806270236, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 92
    created: 75
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9935
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08790812228699785, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8548133108939686, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.654809245158097, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8586309198747712, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7457555672790848, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 128
    best_fitness: 10
    last_improved: 90
    created: 80
    members: [10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046]
    representative:
      id: 9943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9837571666802786, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.631138250056351, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.149367111853987, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.974420361157057, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.9822561000564494, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.681330744539884, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7164002131532071, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 4.774362852475586, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7457903271306584, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9436293331644103, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2569281900228053, enabled: true}
  - id: 131
    best_fitness: 10
    last_improved: 86
    created: 82
    members: [10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4227392323780446, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3767028948443769, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6947665695580437, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 85
    created: 84
    members: [10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2321420396728588, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.288128346687842, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7244813279708899, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5911286765437329, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6185041603811976, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.18981658394988465, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.45472863573096917, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 139
    best_fitness: 8.375803246125079
    last_improved: 90
    created: 87
    members: [10074, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9981
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6891123310804514, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.38803703270071843, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.07736497691788058, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.4673857240844015, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.07932593593655732, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.5674615824985936, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.000649939118871623, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.987659502905984, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3878528764423852, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7071710110485757, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7254365120750803, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9299449377876217, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6241500623279261, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0825675880460683, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.26343447628798144, enabled: true}
  - id: 154
    best_fitness: 10
    last_improved: 99
    created: 96
    members: [10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6467905438237753, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.13781263229411772, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7228673758924615, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.4817731145812987, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.000302383733271, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.569924663111653, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1770702575498943, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.0727593665030373, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.23491833976019258, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8032601923510396, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.191483942218624, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4396904692460237, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2186361320101673, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8429251873784147, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.4244742229665395, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2546024312070766, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 156
    best_fitness: 7.7555919449375725
    last_improved: 97
    created: 96
    members: [10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5328833608330197, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.32334317696583503, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.1343389351474515, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.8397518975207734, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0904935076943783, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9253936154996182, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4044014308798747, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.031229206356047368, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10006]
    representative:
      id: 10006
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5177866761872937, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7927222837461678, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0053567095048206, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8279997822675671, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3263459142619167, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.25581413327224717, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8699264881893858, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.0024873311095411355, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8767905713542816, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1197831632233144, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8029608878586518, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8539728560746214, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3424337662528641, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.527321204587899, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10091]
    representative:
      id: 10091
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.314383775654406e-05, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9263760789507893, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.0486973527274905, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5625096047381295, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3224409637705646, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8698904081020412, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2785924679668568, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4885240609068857, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 4.458132382074488, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.006335596691716849, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5708873676044617, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8571270129547702, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9167504946565785, enabled: true}
champion:
  fitness: 10
  generation: 7
  genome:
    id: 722
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8297403423844871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9665091640150638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2379826944755241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2656674863185833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7621133862948095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12906972634395242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06410571569341247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1144096019567746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0278869256299477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7589333566792803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0230549249729264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9141990862099574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1349745924491479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.649532163399241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020063464885867188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26373592496823317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3780238238126022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9375630327124391, enabled: true}
history:
  - [0, 0.7507374213490948, 0.014272497491312201, 0.09105949775092861, 0, 34, 4, 6, 20, 0]
  - [1, 8.286470955318672, 0.10918787929088337, 0.831464348837605, 0, 148, 6, 6, 20, 0]
  - [2, 8.501776784332543, 0.24638686045584893, 1.2205498826169614, 0, 279, 3, 6, 20, 0]
  - [3, 9.959517368527543, 0.364752522742029, 1.3934108553044244, 0, 395, 4, 6, 20, 0]
  - [4, 9.972238507814573, 0.493065465630721, 1.5661356667124269, 0, 442, 5, 6, 20, 0]
  - [5, 9.972238507814573, 0.8579538484282504, 2.0150042000413584, 0, 541, 4, 6, 20, 0]
  - [6, 9.972238507814573, 1.0278795487142962, 2.1855778682709186, 0, 600, 5, 6, 20, 0]
  - [7, 10, 1.5742581911713618, 2.6343066611098696, 0, 722, 5, 6, 20, 0]
  - [8, 10, 1.2466197543956816, 2.31019393721842, 0, 800, 7, 6, 20, 0]
  - [9, 10, 1.8402101823848165, 2.9116421421350442, 0, 914, 9, 6, 20, 0]
  - [10, 10, 1.4560451337011062, 2.4085622853800412, 0, 1000, 10, 6, 20, 0]
  - [11, 10, 2.003499574559584, 2.786317006570406, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 1.738974140407, 2.591042564208369, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 1.989689992117897, 2.9396686790956332, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 1.7523356310587215, 2.7056663966504213, 0, 1400, 10, 6, 20, 0]
  - [15, 10, 2.0896227418416937, 2.8017581253113906, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 2.334176193489615, 3.129915414671201, 0, 1600, 9, 6, 20, 0]
  - [17, 10, 2.233300976952202, 3.0791138930232598, 0, 1700, 11, 6, 20, 0]
  - [18, 10, 2.230037925094888, 3.11791348517513, 0, 1800, 9, 6, 20, 0]
  - [19, 10, 2.480018746105121, 3.1488721857755384, 0, 1900, 10, 6, 20, 0]
  - [20, 10, 2.1741504182933173, 3.273174407395752, 0, 2000, 9, 6, 20, 0]
  - [21, 10, 2.2375686906287426, 3.229715371359314, 0, 2100, 10, 6, 20, 0]
  - [22, 10, 2.2837558920264005, 3.1664938437631545, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 2.4645766980090853, 3.3677868996831406, 0, 2300, 8, 6, 20, 0]
  - [24, 10, 2.3152804934316586, 3.2519090274704374, 0, 2400, 10, 6, 20, 0]
  - [25, 10, 2.34269947595635, 3.282389790611203, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 2.6100215388802064, 3.4606604730076493, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 2.8245502411137835, 3.5873967986093636, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.827216916750408, 2.853384647794653, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.401372782515574, 3.157089637319215, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 1.7309790075764342, 2.7618637297847393, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 2.193284341202661, 3.093174529353988, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 1.824572984248584, 2.931256836123364, 0, 3200, 9, 6, 20, 0]
  - [33, 10, 2.1459760037306848, 2.983921857384442, 0, 3300, 11, 6, 20, 0]
  - [34, 10, 2.372238175988065, 3.289998814652468, 0, 3400, 10, 6, 20, 0]
  - [35, 10, 2.4470287130304924, 3.406308099143895, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 2.4144518116865914, 3.3861554226258357, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 2.2354209318296934, 3.2159429042209062, 0, 3700, 10, 6, 20, 0]
  - [38, 10, 1.8047552558166484, 3.076449034335907, 0, 3800, 8, 6, 20.01, 0.01]
  - [39, 10, 1.6549359903531664, 2.5226612656734444, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.8704528474093487, 2.927795978901891, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 1.509725882844145, 2.5925724196052613, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.8448734780238834, 2.5599371241204856, 0, 4200, 5, 6, 20, 0]
  - [43, 10, 2.002190426302273, 2.6609513103818645, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 1.6769331028289216, 2.643257380411515, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 1.44701263040054, 2.7070590501661433, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 2.3468126330167878, 3.2195791795369737, 0, 4600, 10, 6, 20, 0]
  - [47, 10, 2.0499937107240847, 2.9335316960673468, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 2.4373311285668673, 3.1597988800745678, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.191921449283589, 3.232206603157921, 0, 4900, 7, 6, 20, 0]
  - [50, 10, 1.6689180774575423, 2.453925998120956, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 2.2764353291295314, 2.8314597559398047, 0, 5100, 5, 6, 20, 0]
  - [52, 10, 1.8683445239010066, 2.9321965607995075, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 1.650950182423836, 2.6413468561989375, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.785733686091443, 2.8228603705299853, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 2.0358494131975875, 2.9964356698634003, 0, 5500, 10, 6, 20, 0]
  - [56, 10, 2.4730990773667, 3.0457621947384004, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 2.168263079500741, 2.9115352879675016, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 2.321132383885548, 3.029672882902169, 0, 5800, 9, 6, 20, 0]
  - [59, 10, 1.8549332291436813, 2.7141206264861126, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 2.240957846855866, 3.102135326146563, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.197452148225476, 2.9834951647536134, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 2.0264587870253066, 3.072606363412969, 0, 6200, 10, 6, 20, 0]
  - [63, 10, 2.3649698233382375, 3.137467614731892, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 2.131845428812806, 3.0968281937400253, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.160454421732534, 2.9201727218659244, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.897673866266732, 2.9292605320873117, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 1.80018282701647, 2.6037753830661385, 0, 6700, 12, 6, 20, 0]
  - [68, 10, 2.1009141903506348, 3.172793909483112, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.1513148153600916, 3.076137298640082, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 1.8782175133846295, 2.6734466680302784, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.949455357241332, 2.9654818053260827, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 2.0181385445771385, 2.8301019286911373, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 2.4248618963799986, 3.261793905257983, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.189931695756801, 2.9924886147985506, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 2.034229855929752, 2.8645304649760637, 0, 7500, 10, 6, 20, 0]
  - [76, 10, 2.4776943383466175, 3.0327160397863557, 0, 7600, 11, 6, 20, 0]
  - [77, 10, 2.61480185903329, 3.035113200934074, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 2.0625156890777756, 2.8912461981427033, 0, 7800, 13, 6, 20, 0]
  - [79, 10, 1.8927785639265744, 2.8875390011983058, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 2.1198677444386385, 3.1436342571524856, 0, 8000, 10, 6, 20.01, 0.01]
  - [81, 10, 2.720377841169643, 3.2236606797816236, 0, 8100, 10, 6, 20.01, 0.01]
  - [82, 10, 2.10323658873344, 3.0204807778036287, 0, 8200, 11, 6, 20.04, 0.04]
  - [83, 10, 1.841758261136147, 2.7956087896398074, 0, 8300, 10, 6, 20.01, 0.01]
  - [84, 10, 2.25653271379109, 2.9025249029525746, 0, 8400, 12, 6, 20, 0]
  - [85, 10, 2.1050151631975984, 2.898490969264953, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 2.2883731722735554, 3.01095306980879, 0, 8627, 11, 6, 20, 0]
  - [87, 10, 2.2016718268539215, 3.013894510691287, 0, 8727, 11, 6, 20, 0]
  - [88, 10, 2.371087443055218, 3.02422270199753, 0, 8807, 11, 6, 20, 0]
  - [89, 10, 2.159653961252602, 2.945718444684952, 0, 8913, 11, 6, 20, 0]
  - [90, 10, 1.9840474541023878, 2.963844382055957, 0, 9001, 12, 6, 20, 0]
  - [91, 10, 2.3286355035765727, 3.0042691801860393, 0, 9100, 13, 6, 20, 0]
  - [92, 10, 2.29859669579985, 3.0790507283042126, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 1.8403643950432422, 2.9957979597015227, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 2.432096694514282, 3.2155289388675192, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 2.795887209117599, 3.2561547518574914, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.1414856160290228, 3.0483194523691894, 0, 9600, 11, 6, 20, 0]
  - [97, 10, 2.4121745352526376, 3.1303386090552574, 0, 9700, 11, 6, 20, 0]
  - [98, 10, 2.0027060847424565, 3.1660605241424817, 0, 9800, 11, 6, 20, 0]
  - [99, 10, 2.551995823103461, 3.2896454669216824, 0, 9900, 9, 6, 20, 0]
# checksum fnv1a64 e43247a1a1ac74fe
