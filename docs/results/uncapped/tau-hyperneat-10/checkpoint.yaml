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

rng: 15117339322541562912 6506854996609091487 2087941438627231071 11960691068772489438 116644324697484460 3626882542449683957 3424837102149681646 6555652018463004653 14604761694646089952 3951023633084745745 10629282278959507616 5922488075332422088 4741941648620721205 17030278060907581346 8640418135398367879 5997788313698779516 12468365315857079507 4685559152836312568 13401565064654339777 6393958110231293533 12796891770924459329 6201332135545824078 18095072356286375271 13778574073830720484 14439694932165216179 7326548338954324856 6453889080524930491 16156135446047091630 827880710345862869 148638946938266839 13155846940749634995 14535418102948779682 12486838921375411754 1057113821994389079 17639205280137743180 6784977536000357529 2509689154368837672 1376624331964814417 7889900999603324694 9370175962609692440 15645263720182477232 14415015406795726976 7244450566159999843 15344593520654604109 236784436411973475 14693503023073037959 13780798675601783844 186546269300746722 1711892662754982351 17946956073986891118 18139617733943331688 3849607717338149953 14849807564472591871 3873148645171298249 2395679258164055033 7813496595964757369 4225827634322940920 4080906274017611627 12728543083329523842 9472031034709505135 18111457337759807183 17014865551101871590 1218738503105393223 6950893163416599088 13803182206293617853 8220385228178143501 1520416405030709571 5441493294196080933 4467726447787961838 192091225065679463 1199433815862442305 11547343294355686032 6899337789659840393 2191399732915478165 7900996738738576064 632015071779177118 10709355733954933468 4189661010070364599 6600512743618587066 10944086214889301120 6624758155684438028 15137412013016291662 3997089635996455539 10293159068831280130 14332389921670377199 2888893385345865015 388536091079280472 15870966227369716726 4271870615942162832 3401173793829460603 14551355067297429250 7800536211444553937 12531558327075181387 8872492815419657325 16432179292389430712 2801700689377438259 15997003851534503563 9436051895560008468 40941062443860606 11639331575965287112 10640043398891166685 15444165208801845202 13989813991750415210 3728353769675275169 16984300512140483635 995407451657095130 3144295581782448742 15801483006980078849 8299210447566805637 946306950122500769 17783038942826718454 2629728869762998227 13809618959156744417 7725429679967130304 160792837760180342 1364271572003439554 2637644947712838741 16464873452769067688 18425888822511589774 4523813102061086872 14634197271050996359 6995156147773627022 251386210135405439 11284838770857262728 7683589051725738494 17333044957946523938 18314401533684854310 4475729463319672953 12786254811783430901 12956325562784725329 11859441121142726585 9809295518866780029 16442036026662929102 7934168231537918779 16826819806693511424 16649166941075673578 6654325476022517447 9189568901346106624 10893085391629472774 3613973868496340363 11365751746598637474 4220667296460803968 15956504813976221573 7985047947824707542 5100363403114002096 9457793487548895499 11424390170159196086 9352614415899263482 6582234293326998750 16363980423940202652 12214071689369331213 10164597075981965000 16911504455343415683 5107829817566089424 12990229261105124287 4586862427423278164 14798971790736336113 2092461044167998202 17445297570713545407 3297567806211948058 9641340039296550109 13547423242477891373 450908812137994564 10832584894777157572 16703347276758424450 831482428000045148 16822048447235546674 14001047971317717325 903763805356064922 3725418695761520136 6819085711971424736 11455423122535393773 6266196364461539486 17478509922192839608 2292236774115996659 6501325697462175948 4372796090499743538 17560418571260654857 16702675440123265427 227104021526692194 18190655866693341897 13077410906488762474 4152068317060935481 7069373544307245428 11435424338772162672 9260465966470903512 14961335593933934946 965538063054898865 9586924200216372240 16649924310092505249 14342932720224428495 16881542162555367096 105816644439513457 14395872800192368329 4152944996932633436 14932365255698144449 8109451329054821832 11454748436617789886 16029954150286164118 1364218208451589176 15294689003713151427 4319378850059832231 5694265355259212282 15227483961361856586 17638849584430635230 9579114692907519895 16733076498924615715 17519009496712473439 17618928235519768863 4761451458272114938 10149464892561864516 3952407741296331296 2686163358861539717 7947031112204407402 2932196820679270761 6032105464737595494 8815699124086561962 1265727791209380487 16239043125052158017 1231781006565421393 13479960849018208680 17679425038978156728 7021336403380276425 17921808239670770527 8606544061649529326 10256582898684138734 4092322193803244331 5527370753365387007 12742734394592741009 14489379618399374040 15321590527802068605 11350284664130230286 5615078660005176560 354716294904513203 2715747522793875538 6782012837148342166 14038365982320883803 10494424047625561033 10764798418769341469 1938857849179638612 2495843913932598354 15020598086067287105 9717960294634271162 13455105074772021809 13119459854596249724 7808113534894830180 167367989139120381 5748263294491668643 6483432729094321723 3255376278707440834 6099511015776012464 6457976414279352388 5001071798991046022 4741089960951026127 9928764073347840339 18313852450988717201 8712339105908470895 13970762329302436123 11980078299654212202 18064942093858944082 15427213676223402403 17309937573508925609 13995495659427987300 165582261297316085 9754950820308488611 12349009873599700755 1276945196506891310 6779709087485895864 18077299096078502590 6366730522496108295 14466166039511674528 3936911188458475892 1709816880404566436 11038772950236225728 11072780895796118250 6560574298929475064 17764791429673413469 7208743165915631365 14638481324602720145 17372059887885164445 8949120041178763243 6735732079584872504 1590906372094018558 5334522822851572742 7019896771433426714 6207576446492750035 5252696126942849580 10941122707961356027 7944401640828403893 10871062846737712399 3668144658819219881 8473714340655763782 14019307496522905810 2321275354710304694 10575228439593819495 2603753460319589595 13601459212695882041 6161303294030143023 4805119850967534058 17199608417892209274 6976172421573293519 9526618049156734578 14453955338907574055 13150712953833252016 6597004094901978441 861909333994555396 854512922518892048 11608987866136781163 15637004394605809466 17957491659305547329 8590725081708483337 3180504953415772740 68
next_genome_id: 10100
next_species_id: 160
threshold: 6
innovations:
  next_node: 16
  next_innovation: 39
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 37], [0, 13, 28], [0, 14, 31], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 15, 35], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 10, 33], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 30], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 38], [9, 6, 21], [10, 5, 34], [10, 6, 23], [11, 5, 25], [12, 7, 27], [13, 8, 29], [14, 6, 32], [15, 8, 36]]
  splits: [[0, 6, 14], [0, 8, 13], [1, 6, 10], [1, 8, 15], [2, 6, 9], [2, 7, 12], [3, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7961873578117158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0713447780384167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2520905426682784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9048191107664982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.884719301317761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8929357049488194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9042504643292513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.367121451774513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6483221061857107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24020401076195486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9723461995355736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.095832938210987, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.1060868763750427, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7961873578117158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5017285755040617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3274735204579077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3286484997659307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9048191107664982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06980681569425395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6416463972847168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.095690258338203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16620266050880725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5376917183661787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9741197254807299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08359588060944986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5026234911959898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9498904576907012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7939807615442784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22742361624915286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8873127579859292, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.491042169265321, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.0128215846433282, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5154822080726795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.939775546489313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6838880531105402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.855686022216835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3462402405880556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.884719301317761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8929357049488194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7091573962189772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.034396825518156315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6573990259098532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8994209622189476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24020401076195486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3050745420957752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2289348461921232, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29893790566010964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.095832938210987, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.1060868763750427, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7252103557667933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0713447780384167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5218982409466137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3274735204579077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9766444300654334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17493555520918824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06980681569425395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5082065108967324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.17339600739387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3233040362232806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6441129708023636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4698044440502347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9498904576907012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1659995540015935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6278632446865583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27543269149060967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7998154708205085, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.265016816548667, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.260880317593098, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.338064837784581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.755773217637278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6854185304710957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1237092229835044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9435397862289363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17493555520918824, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.5076831811165152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5082065108967324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.122121318061401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03717557426078644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3781475162491701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7109985954541125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7754022932201652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9498904576907012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2387000576056284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.241819700028288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.491042169265321, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.3010117229612446, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5154822080726795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.835007090051787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5374640955304186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.855686022216835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.674453304560455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9964105335161955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3864072397281344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.73891582750514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8160348514632128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3748711110781198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24020401076195486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9581449769588077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9723461995355736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3551207057649757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08873975742599904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0573200971361159, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.095832938210987, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.8652332210133007, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5154822080726795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0713447780384167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03047049848822908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1541375009204888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.855686022216835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9048191107664982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6129879421578686, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.9964105335161955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1402044734238619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7091573962189772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.733542837777959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6483221061857107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3566286206604842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.874495123897716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41318799893385516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11402891687119193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9274922290572488, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.095832938210987, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.2940198457613565, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5154822080726795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9313462462435314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21882342455449938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4241339904915256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3961203536041691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9964105335161955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3864072397281344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23922284956241768, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.733542837777959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3748711110781198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2952400908552053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2060066918565533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5053809175343258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04807974231794969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.0328682927355501, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.8652332210133007, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4141127012171781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.755773217637278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05409361693265924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9048191107664982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29400009526933507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5076831811165152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5082065108967324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9042504643292513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30454736987253694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.367121451774513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6483221061857107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08359588060944986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9498904576907012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.036495039745941926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.095832938210987, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.260880317593098, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6040653239211131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0713447780384167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6838880531105402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.373789250914678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1591251972081607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.9964105335161955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1217291926811424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9042504643292513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8782991549779772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.367121451774513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3748711110781198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2952400908552053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6485026762991775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4650846068237127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5063626197019191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13749702189136814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11402891687119193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.0328682927355501, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.0884669838607188, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7961873578117158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.755773217637278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3274735204579077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8130118744399584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9048191107664982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37298974040086397, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.6309281265010453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8929357049488194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9042504643292513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3452861165680518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3137475159348972, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07612244888048905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7306218970502731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0126843087130315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9498904576907012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7939807615442784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22742361624915286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.491042169265321, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.6038756820863116, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4141127012171781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0713447780384167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2520905426682784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.5939167516797014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5082065108967324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.095690258338203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07915612695157878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2850719830005404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.008251603973663535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08359588060944986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9723461995355736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7939807615442784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4161356963972419, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.491042169265321, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.1060868763750427, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4141127012171781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1078120127659408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6448983709984554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6838880531105402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.29962939492239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.5076831811165152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3864072397281344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7091573962189772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3452861165680518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.733542837777959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2529194367532668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08359588060944986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8840131838228076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5332505347784393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5053809175343258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.491042169265321, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.4091214270871602, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4141127012171781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7950688473322305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6854185304710957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013483234507292718, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.5076831811165152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5082065108967324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.095690258338203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3233040362232806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9741197254807299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0717069003241853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0126843087130315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9498904576907012, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4712480048798732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.012967536408539537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27543269149060967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.655710772080325, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.260880317593098, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6021809326952297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35521075531834756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9312082203516413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.913472634833333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2656444963006575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7379304302320537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364099023378754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5035413041191313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9368223732743315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9765217615349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36756247827148825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4854476410162636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8416919625963513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4467771989670066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7468454649276393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.5123847396701555, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.134643435898452, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.560630525589402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6021809326952297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35521075531834756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9312082203516413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.913472634833333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8812115584067888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3891236372855267, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.435714628697057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364099023378754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2318632875200342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9368223732743315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0937198465432243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6950216531281155, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4854476410162636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8416919625963513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4467771989670066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7468454649276393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.5123847396701555, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.134643435898452, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9985147175076793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3986241261032253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3123545157367117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.913472634833333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.867864901130621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47992285976907884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2010890364123312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087723151480824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8191023726031821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5662031140869549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9765217615349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6463055388866805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6525703237946607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.426811831454644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41534651189942284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.21576127737740708, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -0.30473470078889403, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6021809326952297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35521075531834756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9312082203516413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.913472634833333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8812115584067888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4150083360470512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7379304302320537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364099023378754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5035413041191313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9368223732743315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7207171611029043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9765217615349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36756247827148825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4784587881431571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2850237261396775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4467771989670066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7468454649276393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.2019159931603277, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.134643435898452, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6021809326952297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41499547103898743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9312082203516413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.913472634833333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8812115584067888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.322941527211818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2788044084295286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364099023378754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2810125790139486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0926408222555073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1935076191997958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36756247827148825, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4784587881431571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3580938431852887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4467771989670066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7468454649276393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3016040576859239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.3840300886302299, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.134643435898452, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6021809326952297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35521075531834756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9313966764750251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6945236689447514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1873642751186795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7379304302320537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07549515069713886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087723151480824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8191023726031821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9765217615349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2479352469398614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5630222637240161, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8416919625963513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9831981485115282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.7342557837444434, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.134643435898452, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6021809326952297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41499547103898743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0041540010957775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3402501235646405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8812115584067888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7032160745913726, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7379304302320537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06351768241586409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5035413041191313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9368223732743315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4049157876156897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6107675895071007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2949988097102438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3580938431852887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4467771989670066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7468454649276393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.3840300886302299, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.134643435898452, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.603564786048342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6021809326952297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41499547103898743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9312082203516413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1656800763899673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8812115584067888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3891236372855267, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7379304302320537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364099023378754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5035413041191313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3044865693366998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9765217615349693, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18076439505898245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4784587881431571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6888189770420263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4467771989670066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7468454649276393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.3840300886302299, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.134643435898452, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5648260718092244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35521075531834756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9312082203516413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.913472634833333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40785830372031695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36351356357536824, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7379304302320537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2364099023378754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1401447998850942, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9368223732743315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28751667644387857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15911862833304405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4854476410162636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8907488757391606, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4467771989670066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0724677240346887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.5123847396701555, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.134643435898452, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.162214296128794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01883437355437545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010895576970057191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.140867063334631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.30640461025737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5389295913937842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7618557058804662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5548507259011353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3902262169505746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6072261181078799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018000879414445503, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.2590311616073042, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.013585135035248053, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.162214296128794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1282917205998431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010895576970057191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.140867063334631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3941763163898777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8725150009825652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.30640461025737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5389295913937842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7618557058804662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5548507259011353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3902262169505746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7970697574942185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4670221154534555, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.7523061664811506, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.632338873704342, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9521617448879147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29647991666024465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8206455774268508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.018782330036828082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.140867063334631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6757000801386297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8693913269279927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8806998918737164, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5389295913937842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.571923415373604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6206682936489641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3902262169505746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17543383156732073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018000879414445503, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.160401956558008, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.8138761677837434, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.162214296128794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.038066015450803015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010895576970057191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.917876489237652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.269078657740934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17660990737072038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.618197246508412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.020296747075410678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3430276424670515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5389295913937842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7618557058804662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5548507259011353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9943927681909019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49344779191890764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.222757823481901, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.4769958648851136, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -0.20509782091746653, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.162214296128794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01883437355437545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010895576970057191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.140867063334631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4418651655991033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8118466081468658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1484964802243467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4229350966579147, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8692750808360808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4987740172699865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05662989916875438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0763968817055822, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5548507259011353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5873375662373014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17543383156732073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018000879414445503, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.2590311616073042, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.013585135035248053, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0937393699149272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01883437355437545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010895576970057191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.677314909927862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2220434751189131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.711514763330319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6844901067385292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0582220123561332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7618557058804662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5548507259011353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2063802244672481, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3724327804955445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018000879414445503, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.2590311616073042, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.39480428421937364, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0948855254012297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01883437355437545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8944120434430722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3968614216972116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4196050538527185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.30640461025737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4987740172699865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3326572625937543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3040290156988354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.023109735210548488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3902262169505746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17543383156732073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4553523139838207, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.4953109880811173, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.4375171889472648, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9521617448879147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.559273808142758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8944120434430722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.82320149466626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.982864371830376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1773071620134392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4987740172699865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5389295913937842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.386572536417585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47602408287188913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3902262169505746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17543383156732073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018000879414445503, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.160401956558008, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.013585135035248053, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.162214296128794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01883437355437545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010895576970057191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2108742559591534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5727356220625698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4403516033543005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5389295913937842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7618557058804662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5548507259011353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020871344609059483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6072261181078799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3158892948276834, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.2590311616073042, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.013585135035248053, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34589239393767574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.038066015450803015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010895576970057191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7711934215958697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.140867063334631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.269078657740934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4123071169491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7598096499422715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.020296747075410678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5426572195197634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.962165853353127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6108049771918735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.961888278434171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.234004351928127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3921040247668297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8646522491074109, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29415678613936125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.222757823481901, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.4769958648851136, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.013585135035248053, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.162214296128794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01883437355437545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8944120434430722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.140867063334631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.30640461025737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2177804204435736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2944504756540194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.959905884679414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7618557058804662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5548507259011353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3902262169505746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6072261181078799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018000879414445503, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.2590311616073042, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.013585135035248053, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0774480056100337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.00163033555262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634848056365556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4120530964164352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5471548916330298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.590332218858572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22647204693889947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9027186137133429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9440255158758165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6837642899020737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9615762571339763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8938959190640354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3510150087807866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3686432020092911, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.2555616538197759, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.1265266560819813, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0774480056100337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.00163033555262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634848056365556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4120530964164352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8765873191741758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0237689005156476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.590332218858572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.063276019843702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11323158143708986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9027186137133429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6532983068511036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44807318522108974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6837642899020737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9615762571339763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8938959190640354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6896947075634751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3686432020092911, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.7025373785349305, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.531359900958371, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0774480056100337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.00163033555262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.495188932184226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4120530964164352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5471548916330298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.011583045598108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.590332218858572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49880434843930055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09707839427868925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24064377277103377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6837642899020737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9615762571339763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4479157171013548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3510150087807866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3686432020092911, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6485144039278266, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.1265266560819813, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0774480056100337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3311416786589587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27814573561971506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.249009884547228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.33125712862623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12907390521988948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9027186137133429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14997979308797948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.237774330025689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8186504287387746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.4195950586738304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44464669856471134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.093716678410281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3686432020092911, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.999688391587099, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0774480056100337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.279265942341364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0007274240481843774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634848056365556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6497843513148335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4725518136684839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5486167242438718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.590332218858572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02125767248664004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7017560610880291, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9440255158758165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6837642899020737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9615762571339763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8938959190640354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4616074887748653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9875026527019553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3250813361696425, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.2555616538197759, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.1265266560819813, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6025506105639649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.00163033555262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6938193895952917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634848056365556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4120530964164352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27814573561971506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8811406236722932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.590332218858572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.192756962502926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22647204693889947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9027186137133429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9798137778205892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6224974723824424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1963975796725863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9615762571339763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44464669856471134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3510150087807866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6147080011906056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.836859254732598, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.1265266560819813, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.00163033555262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07420824369203999, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4120530964164352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6471656789608277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.590332218858572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4619594723060631, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9943891718910831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22525695177671645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8353737245034674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9615762571339763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44464669856471134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9050550069516479, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.371082656336086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3686432020092911, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.04958421807697555, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 3.0220051935075807, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6938193895952917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4910425311364881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27814573561971506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.33125712862623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.192756962502926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.592821710557806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7230302789288088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6968144969761212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41585593840627133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5967431154575857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19362947586132218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.093716678410281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.435195935762899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4244292153934204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9529529952138265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3494343708290677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3164577730819782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9142260708899512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36147615510410414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9791421923750865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2696822357438933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2189083799364626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17021134316513392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0769703313036585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5970089456101331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35313051050238153, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8502266908176718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.478375159466371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4029946731459032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7278258746789507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35670581514922994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5676148312610089, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16011101573691777, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.3415861543709164, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.562563399336786, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4244292153934204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3530753043072674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3643769641709524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5461303981682378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0615147486435879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0995828038379258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5804905335411354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4107795123414024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9922014272341423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.437825323846481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5348906046894746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.620819723783073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35313051050238153, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0330922778886351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5713760472505722, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4029946731459032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7193128488822367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03802794575352597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29795916258103344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1884580858220493, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.0816060418090734, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.2347673879639811, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4244292153934204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11745569546065382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3643769641709524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5461303981682378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1225616691403808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5933328145972232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5804905335411354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.579695664028158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9922014272341423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1119997998795717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9467876912605755, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7432113135991915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2931645113204182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.396964483598643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6063637517567877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.700459136280855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830347176729481, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03802794575352597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.035695104862017546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14669533412934932, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.0816060418090734, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.9911230204114857, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4244292153934204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9529529952138265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03341430737687334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5461303981682378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.287074936073166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0995828038379258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9791421923750865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4107795123414024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.265215460530262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.437825323846481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0166877893778086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7432113135991915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35313051050238153, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8502266908176718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.72688809507143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9038659068183176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7278258746789507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03802794575352597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06961269405062848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8502666849537404, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.3415861543709164, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -0.44151773749294454, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1329843185723036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9529529952138265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3494343708290677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3164577730819782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9142260708899512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5124394925344052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9371460506687799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2696822357438933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5784565497615201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17021134316513392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6716689202873356, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5970089456101331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35313051050238153, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8502266908176718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.478375159466371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4029946731459032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7278258746789507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35670581514922994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5676148312610089, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.345475525679016, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.3415861543709164, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.562563399336786, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4244292153934204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7771605672744382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3494343708290677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5446858169402307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9142260708899512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.77387659580101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8403477071720538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2696822357438933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9336771698462933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.437825323846481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0769703313036585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4128379618818516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2554081670025662, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8502266908176718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.478375159466371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4029946731459032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7278258746789507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8135573609866054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5676148312610089, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0873924680021434, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.4803987119724443, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.0847895519039985, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7961873578117158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2339324913834373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09667467819396591, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.3838449752909432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6348561421923697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7888632319056583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8713342173970786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.367121451774513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1281276098087574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34509297817017287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4671549679049094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.327953870729357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9862859094360932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3963269655785764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8345996437128416, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6049506837775853, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.646115674781124, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7961873578117158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5964111577324336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.419431386850638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.018363483597321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.246268387047544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6760364176219362, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.3838449752909432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7424505129722045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11742581322272144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5144598441820474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0119814229828568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3204784442706361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27066612236828147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4671549679049094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.561401849285954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9862859094360932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.817514268649322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287153209664365, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6049506837775853, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.0552602173631835, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7926455458791204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.560271176682524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6838880531105402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.28755541848926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.246268387047544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26655918406581053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6000198033280434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.872385091047568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5206627672790776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.733542837777959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4855064182431572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12445267921155168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4671549679049094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1232419106386825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.909598028421307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09544919675817043, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6049506837775853, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.260880317593098, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5154822080726795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.197302619756123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03221096581297048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6838880531105402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5376387053962055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6760364176219362, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.3838449752909432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.55611506898509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1422859062591857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.159071888314684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0119814229828568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4855064182431572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6747525218300083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4671549679049094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0445586313262674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6192467552358325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5053809175343258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7061833555587986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.7034033803108739, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 3.137197644063294, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7318005852890643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17615989016778566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2339324913834373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09667467819396591, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.3838449752909432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8790971616515062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7888632319056583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0122267118522166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.367121451774513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3351651942197769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0355314738200674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4671549679049094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.29789870545462, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9862859094360932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3963269655785764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1697292595392483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6049506837775853, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.089717643064456, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9782050087975254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.140654874366759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.11584375294451721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1634850811150104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.012035412527153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9737187564742054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12713514853826613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.536968750384499, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7245902223005386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.17076557949325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2129563673862007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.010091788919885936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43687674107987473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9907954494872461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.115058676644581, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6864382985508857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7936592658734047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6866555525443041, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.9563100491027785, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8017331365696836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9647611723529976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7906390787792364, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.237878568770642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5496867340341587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.50551429196286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.539744337675694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -1.2006359254380408, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8925027298564249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3225462960463714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.92244092309626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.52045908881466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.2981223773922572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0133931588783165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40808148199477434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8761365778748096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5625698759037203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6855827215060044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6884504618714313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.178142763650184, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.054804432286593596, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.4563169134390389, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.1549594064669577, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.766040244843516, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9583693309893958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8437720828670585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19051152901874446, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9045667182747998, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.183364777141616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0598744382056928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.3958953448789877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5264445736876926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4291865814554896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.6887371846005808, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1646746905562728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3707801094849352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.031979254885288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7230340973838217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3902710850859472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8796681801211748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6680423081226876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3157150590604698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2535773149738636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0579283584051784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1428607387801324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.0916420107251383, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.843019647836821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5187822675371567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9854446495046973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.594433949873812, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8553213148454986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.8411831104490268, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -0.8950643293799825, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0549604240248867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4086879111802734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8775872907612055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7103252888666682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3713439179947402, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21861623041802408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.016552728740255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8349135362090043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.988538057419093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1355485961752907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040027633739657204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7182047007059329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.513338539679413, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.030640855977541, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9426770235194186, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3402178204832015, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8671365291797217, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9152243876617985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5068523926697363, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1023653817121832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43316390011296513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5249433303300188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0344729201270757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2682885957748207, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.2517977438922028, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8483037300297431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6308639908815388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.065517805473943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8741630396717774, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2598398086961473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7978064773050604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.18342028443227337, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.3845946399503077, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7533800030814415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2256500387365148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3631256708062054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14963569758125672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.128740397205565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6510072892949653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.8616707059946844, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.2338218894926023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5128173466045785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3644613012506674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8713254079108324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.243254166358685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5798195450632142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.3988391754151532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7679149417490878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09140565735198147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27343849962435685, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.2773866914193244, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8033983619645104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4570789003862181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3954119426755669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.992218483237644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8396384016596665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.9475956291146237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.341727046210939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0828342583643673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7573086617776901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.621383567961213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5554726165376356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3317659774963121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1979442155929105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02672081664625718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8113970623572004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.07247012265312192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3592648158716686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7242590914680693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8699830659002198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1313733767459041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0439782623847873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.9034302247860511, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.5731566790764954, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1979442155929105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1239641349554115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8113970623572004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7424099775768308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3592648158716686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7242590914680693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6214497424255767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9104866968986634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.050819776670943284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -1.267057208923883, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.24663199939389724, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1979442155929105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.052998452737811313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9074695565803954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.884719301317761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17920191538940616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8445252676022417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42584948798819816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9104866968986634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0439782623847873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16493334431938286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -1.9383133750175894, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.5731566790764954, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1979442155929105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1239641349554115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8113970623572004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.884719301317761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3592648158716686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7242590914680693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8935988850413004, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06722274148657936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9104866968986634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0439782623847873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.076717848959936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4678453283493205, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -1.6821041311028853, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.5731566790764954, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1979442155929105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1239641349554115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8113970623572004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5729826780841676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6688221024937576, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.884719301317761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5021169293686802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07215122692573206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.804265041476496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9292079215788419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.107654098479804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8696486306117172, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1038799784032064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38447354682196944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -2.1278907948464907, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.5731566790764954, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2442965300114908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9095500933950562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0159618756699669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6695886938289615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9064702329757353, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.884719301317761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3592648158716686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7242590914680693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8699830659002198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6161447801715244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0439782623847873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -1.267057208923883, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.5731566790764954, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1979442155929105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1239641349554115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8113970623572004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27000970912481304, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.884719301317761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3592648158716686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.522925960899558, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8699830659002198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9104866968986634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0439782623847873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34059769997605815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42565638284236995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -1.6327315731715586, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.5731566790764954, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8244627238400106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1239641349554115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2723364010778053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.6800187841197999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29555820952198353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7242590914680693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4696584298487436, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4220875868968363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0439782623847873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -1.5829334962729031, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 0.5731566790764954, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79795942679271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8491652562754105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.273894557414091, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.512803644814781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.959224798807215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5621852282251327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6845842924043644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8545500326823815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7171598962251133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6720553039461662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5437749882742717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.839441093806887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1851728101359291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.031974620388024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.956415890022951, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.46338366780688256, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.7268265839607904, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8491652562754105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1291481109613832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0879456443762946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07902471206610562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284747949885698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9572353107624845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.656169394188623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7080282656894293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8545500326823815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39474013377155703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08267476834126453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.839441093806887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1582001697026445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.031974620388024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5570648852080322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.8777436860860108, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.1265266560819813, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8491652562754105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7640476388834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.512803644814781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8826079187447413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.656169394188623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6845842924043644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8545500326823815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.845871391637506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08267476834126453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.839441093806887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9523290901332676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.031974620388024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6299672578231428, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.2624873225620266, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4075511802369002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197776323815342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.142865561798077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3126552427981846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22062311267411644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7017016203526834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.321239950187566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0806122878516562, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.023554314148127142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1712707509501814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.468604270179977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7536514414341133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15571133605732046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7017016203526834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.321239950187566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6423422117839014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7017016203526834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3453607968258692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.321239950187566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9248526859068866, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.9330370520297553, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 1.9052700103052427, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7138075000563229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9050833408926691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5844773644182486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4039416271928715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9017851790422453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5379054196432411, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.321239950187566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 3.1211462113669977, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7860513435736881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.363383854156202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1980299528578167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2758398102852824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6560450651629528, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5848170873698366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7075118481793703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20377283809468283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9571477079658117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8965952412355355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6560294872344867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7017016203526834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3906729781871666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2831066293638544, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8343036371357424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6341380481540677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3684234082363962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36162495871376127, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5382074569366582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.066133669393559, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.2956551329918673, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5588251143708172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.009013483277734213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04418842354777519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.903006478781632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6127656577817817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0375653816987276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7017016203526834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.321239950187566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.11514181249296596, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.9794471336761137, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3595006805278995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5835694910629106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5169539918562351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39283558473001506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0541640556046716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7812687950216974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.321239950187566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3118452483333386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27116771393652284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.062600263925163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.885856509430843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3049174485504564, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4280689257953887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4045085012220075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17197329033138808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7521866896874918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6708620062693715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -2.0514727356470583, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5330999287587197, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24019411544806485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09722765305671577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7017016203526834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9481750593453528, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8325991410707934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6586696773828218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9350379466145871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344176279450198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3324368908697126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08584423496314958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3732691930668213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8752819703271562, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 0.5574243112757884, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8070255170863254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.308412711373264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.197026857643912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.331212414793772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6977472521876044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6179316038222586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7017016203526834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3268614787896975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5292905989958228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9224370582264014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3084494778073015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2873266355418329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6482312284940449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.939448693842111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.963706511457345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9202918226465435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7231256474356769, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24691552719599186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5091857113944906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5505671466299398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.321239950187566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9489938065735191, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9412623380783873, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: 2.8078459447146944, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24421431805154226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9529529952138265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3494343708290677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2949048501537845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9142260708899512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3793491935271933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9118673870114746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9407718600529538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.660650282821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2724522390008293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0967570620339364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8980943066519338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1198269176038601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42236701049539005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.478375159466371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4029946731459032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7278258746789507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35670581514922994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05604984668785673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3170264242775401, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.4335518335118749, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -0.4679805100622284, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24421431805154226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9529529952138265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49648521627563114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2949048501537845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9142260708899512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36147615510410414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.672937652259926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4379527582221328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.660650282821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17021134316513392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5348906046894746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8980943066519338, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1198269176038601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37080373133431693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.478375159466371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4029946731459032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7600991546487863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35670581514922994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05604984668785673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3170264242775401, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.0816060418090734, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -0.4679805100622284, enabled: true}
species:
  - id: 34
    best_fitness: 17.252496088469535
    last_improved: 48
    created: 23
    members: [10000, 10001, 10003, 10004, 10008, 10010, 10011, 10013]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4141127012171781, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.755773217637278, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1435073193822385, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.09054866109856086, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6402063351131848, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9048191107664982, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: false}
        - {innovation: 7, source: 2, target: 6, weight: -1.3838449752909432, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.978269204106468, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.931821548152629, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.9790054821843448, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2737907959846138, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9506316561268862, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.850332764549069, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3065142778684566, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.26013948707798107, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.22009249582315393, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3624903862891244, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: 1.095832938210987, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: 2.1928622579972554, enabled: true}
  - id: 105
    best_fitness: 10.025330057962172
    last_improved: 95
    created: 63
    members: [10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9985147175076793, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3986241261032253, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3123545157367117, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.913472634833333, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6402214430721129, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: false}
        - {innovation: 7, source: 2, target: 6, weight: -0.47992285976907884, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8885081694522939, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.087723151480824, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8191023726031821, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5662031140869549, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9765217615349693, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6463055388866805, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6525703237946607, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.426811831454644, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.16809439405935525, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: -0.21576127737740708, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: -0.30473470078889403, enabled: true}
  - id: 133
    best_fitness: 10.74906797845702
    last_improved: 89
    created: 81
    members: [10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 10, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.162214296128794, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.01883437355437545, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.010895576970057191, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.10677233576382489, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.140867063334631, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8743652579484944, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5318930315551903, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8126163479215923, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.30640461025737, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8795636462787257, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.0024542358574835554, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.941568025758286, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7528794496888012, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5389295913937842, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.7618557058804662, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5548507259011353, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3902262169505746, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6072261181078799, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.018000879414445503, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: 1.2590311616073042, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: 0.013585135035248053, enabled: true}
  - id: 141
    best_fitness: 9.968414926818554
    last_improved: 91
    created: 86
    members: [10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6806597432014803, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1220107650594267, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6938193895952917, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5186329614954801, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7180807801587722, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.27814573561971506, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9643866860958068, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.374527707505794, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.33125712862623, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.192756962502926, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4619594723060631, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7230302789288088, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9798137778205892, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7184876868642227, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3411195218492885, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.4195950586738304, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.44464669856471134, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.093716678410281, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.435195935762899, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7368412014526589, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: -0.6438762944191982, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: 2.5285778848067757, enabled: true}
  - id: 145
    best_fitness: 10.859302268578308
    last_improved: 92
    created: 92
    members: [10042, 10043, 10044, 10045, 10046, 10098, 10099]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5700842092723918, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9529529952138265, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3494343708290677, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5461303981682378, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7056452785013625, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.008171836176220582, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5804905335411354, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4525848062027351, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9922014272341423, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.17021134316513392, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5348906046894746, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1992825307888042, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.17924359195900486, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7109231408504213, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.978319463696283, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.345414156572049, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7278258746789507, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.35670581514922994, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9210755504790727, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.14669533412934932, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: 2.0794100169376755, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: -0.33806793621508247, enabled: true}
  - id: 148
    best_fitness: 9.888797584905205
    last_improved: 97
    created: 97
    members: [10002, 10048, 10049, 10050, 10051, 10052, 10055, 10056, 10058, 10060, 10062, 10066, 10070]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7961873578117158, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2339324913834373, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.514282132387355, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9415389844794189, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6462808693939985, enabled: false}
        - {innovation: 7, source: 2, target: 6, weight: -1.3838449752909432, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6348561421923697, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7888632319056583, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0336388259272922, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.367121451774513, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1281276098087574, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.34509297817017287, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7978373329799234, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.327953870729357, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9862859094360932, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3963269655785764, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0761165090186304, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: -0.6049506837775853, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: 2.260880317593098, enabled: true}
  - id: 151
    best_fitness: 1.5412198439815905
    last_improved: 99
    created: 99
    members: [10012]
    representative:
      id: 9923
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7430344399335131, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1979442155929105, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1239641349554115, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8113970623572004, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.4692063905546866, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0238989754086592, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.433940907590259, enabled: false}
        - {innovation: 7, source: 2, target: 6, weight: -0.884719301317761, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0549062512360692, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3592648158716686, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7242590914680693, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.784031863585313, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8699830659002198, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9104866968986634, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.037345414463542226, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0439782623847873, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.24625696468400782, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5715993253854639, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.16257140844007245, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0953031554639801, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: -1.267057208923883, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: 0.5731566790764954, enabled: true}
  - id: 157
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10005, 10006, 10007, 10009]
    representative:
      id: 10005
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5154822080726795, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.835007090051787, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1653490219837002, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5374640955304186, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.855686022216835, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.674453304560455, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1678006261611425, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9964105335161955, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3864072397281344, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.73891582750514, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1470179859616647, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8160348514632128, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3748711110781198, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.24020401076195486, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9581449769588077, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.9723461995355736, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3551207057649757, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.08873975742599904, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0573200971361159, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: 1.095832938210987, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: 0.8652332210133007, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10047]
    representative:
      id: 10047
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4244292153934204, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7771605672744382, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3494343708290677, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5446858169402307, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9142260708899512, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.77387659580101, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8403477071720538, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2696822357438933, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9336771698462933, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.437825323846481, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.0769703313036585, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4128379618818516, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2554081670025662, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8502266908176718, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.478375159466371, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4029946731459032, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7278258746789507, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8135573609866054, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5676148312610089, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0873924680021434, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: 0.4803987119724443, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: 1.0847895519039985, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10053, 10054, 10057, 10059, 10061, 10063, 10064, 10065, 10067, 10068, 10069, 10071, 10072]
    representative:
      id: 10053
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9782050087975254, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.330774507593048, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7306819270903397, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3524299570439906, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.529437842653832, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.140654874366759, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.589617049913214, enabled: false}
        - {innovation: 7, source: 2, target: 6, weight: -0.11584375294451721, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.1634850811150104, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.012035412527153, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9737187564742054, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1864765507539357, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.12713514853826613, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.522329479077925, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.3513123194854115, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.536968750384499, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8917626423818822, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8206524622415533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4096841125477326, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3725453741388622, enabled: true}
        - {innovation: 22, source: 1, target: 10, weight: -0.351073827535366, enabled: true}
        - {innovation: 23, source: 10, target: 6, weight: 1.7080195539908747, enabled: true}
champion:
  fitness: 17.872674896296264
  generation: 57
  genome:
    id: 5776
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6027908151648906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1483949847751829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16382728262749946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2637114693539868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07832063802664363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07111417469345113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4751920176957488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2500369418101613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9192343218099728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24811014840973228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5895876200018179, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9627331808155706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5105165378308276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7480149146242532, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3476186626461173, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6997342615295687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5080157522871027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21081215028222577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7369532599851316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6564780831169974, enabled: true}
      - {innovation: 22, source: 1, target: 10, weight: 1.7786707297365902, enabled: true}
      - {innovation: 23, source: 10, target: 6, weight: -1.7137979371166552, enabled: true}
history:
  - [0, 0.14604840273447522, 0.001634053685407142, 0.014602753760269762, 0, 88, 4, 6, 20, 0]
  - [1, 0.7950307358554878, 0.013179625819201592, 0.08222809730024158, 0, 130, 5, 6, 20, 0]
  - [2, 10.96311625703863, 0.15562841863879315, 1.1112674704464904, 0, 295, 8, 6, 20, 0]
  - [3, 10.96311625703863, 0.286381658587249, 1.1723278273151676, 0, 307, 4, 6, 20, 0]
  - [4, 10.96311625703863, 0.4325035248185487, 1.279235528166051, 0, 400, 4, 6, 20, 0]
  - [5, 10.96311625703863, 0.3688848221880114, 1.3344765543914967, 0, 500, 2, 6, 20, 0]
  - [6, 10.96311625703863, 0.3821055974850864, 1.3809642798262385, 0, 600, 3, 6, 20, 0]
  - [7, 15.931795203075186, 0.7943761726390558, 2.726805214319604, 0, 770, 4, 6, 20.01, 0.01]
  - [8, 15.931795203075186, 0.716898019328048, 2.133075814837763, 0, 800, 5, 6, 20, 0]
  - [9, 15.931795203075186, 0.7509534430267649, 2.168755497025434, 0, 900, 3, 6, 20, 0]
  - [10, 15.931795203075186, 0.7884098355013243, 2.0866483452918483, 0, 1000, 5, 6, 20.01, 0.01]
  - [11, 15.931795203075186, 0.8088187406874455, 1.9837030160377658, 0, 1100, 5, 6, 20.05, 0.05]
  - [12, 15.931795203075186, 0.9809727874513332, 2.2674224953589546, 0, 1200, 5, 6, 20.12, 0.1]
  - [13, 15.931795203075186, 1.0859948836251194, 2.344774522063581, 0, 1300, 3, 6, 20.31, 0.29]
  - [14, 15.931795203075186, 0.8976888046835292, 2.20729282194298, 0, 1400, 4, 6, 20.41, 0.34]
  - [15, 15.931795203075186, 0.9744135830084143, 2.2186725364249176, 0, 1500, 6, 6, 20.65, 0.58]
  - [16, 15.931795203075186, 0.8747743428727773, 2.1633185358194464, 0, 1600, 6, 6, 20.97, 0.71]
  - [17, 15.931795203075186, 1.3226877892854672, 2.969249719751559, 0, 1700, 8, 6, 20.88, 0.66]
  - [18, 15.931795203075186, 1.385522644245535, 2.5971269529345387, 0, 1800, 7, 6, 20.74, 0.76]
  - [19, 16.416778178144053, 1.7272712705950843, 3.0235374020178662, 0, 1957, 9, 6, 20.56, 0.59]
  - [20, 16.416778178144053, 1.758929936594831, 3.287484027325211, 0, 2026, 8, 6, 20.47, 0.61]
  - [21, 16.416778178144053, 1.1684530636391257, 2.7476077971560504, 0, 2133, 6, 6, 20.49, 0.57]
  - [22, 16.416778178144053, 1.07289434754603, 2.5927621073337193, 0, 2215, 5, 6, 21.05, 0.85]
  - [23, 16.416778178144053, 1.1749747498247756, 2.4311359202109704, 0, 2300, 5, 6, 20.41, 0.33]
  - [24, 16.416778178144053, 1.658799613719974, 2.9805337197747845, 0, 2400, 8, 6, 21.19, 0.83]
  - [25, 16.416778178144053, 1.7033147931841304, 2.870637835283058, 0, 2543, 9, 6, 21.31, 1]
  - [26, 16.416778178144053, 2.1359725969531103, 3.489630858450123, 0, 2624, 10, 6, 21.29, 1]
  - [27, 16.416778178144053, 1.986628734870779, 3.2935560372018813, 0, 2728, 12, 6, 21.28, 1]
  - [28, 16.416778178144053, 1.5279708416927498, 2.5214782406324066, 0, 2800, 12, 6, 21.29, 1]
  - [29, 16.416778178144053, 1.2287215516545007, 2.552884176423638, 0, 2914, 10, 6, 21.49, 1]
  - [30, 16.416778178144053, 1.3562685252245017, 2.528780549878237, 0, 3031, 11, 6, 21.52, 1]
  - [31, 16.416778178144053, 1.3460293548544806, 2.57453190747052, 0, 3121, 12, 6, 21.51, 1]
  - [32, 16.416778178144053, 1.6766191752281208, 2.5634487050883683, 0, 3229, 13, 6, 21.66, 1]
  - [33, 16.416778178144053, 1.4677484452803042, 2.788691318150858, 0, 3320, 11, 6, 21.47, 1]
  - [34, 16.416778178144053, 1.7413963365101883, 2.9165979942470766, 0, 3431, 12, 6, 21.65, 1]
  - [35, 16.416778178144053, 1.9055081880618951, 2.9542863702936106, 0, 3525, 13, 6, 21.36, 1]
  - [36, 16.416778178144053, 1.564297774521859, 2.783992111743958, 0, 3612, 10, 6, 21.7, 1]
  - [37, 16.416778178144053, 1.708040446241263, 2.9373948401610144, 0, 3714, 11, 6, 21.57, 1]
  - [38, 16.416778178144053, 1.5503020953067923, 2.6510850961598993, 0, 3804, 12, 6, 21.7, 1]
  - [39, 16.416778178144053, 2.1923690991231974, 3.3598029755381855, 0, 3914, 10, 6, 21.63, 1.01]
  - [40, 16.416778178144053, 1.7705198895427063, 2.8474832343710124, 0, 4012, 10, 6, 21.51, 1]
  - [41, 16.416778178144053, 1.8011172211386155, 2.9674525757538386, 0, 4107, 10, 6, 21.73, 1]
  - [42, 16.416778178144053, 1.9201732286068443, 3.104368457356452, 0, 4220, 13, 6, 21.75, 1]
  - [43, 16.416778178144053, 1.7977943020332823, 3.09220398318269, 0, 4304, 12, 6, 21.6, 1]
  - [44, 16.416778178144053, 2.0412817721858008, 3.15933607812494, 0, 4406, 13, 6, 21.7, 1]
  - [45, 16.416778178144053, 1.8439651651986448, 2.8633421269686434, 0, 4509, 12, 6, 21.72, 1]
  - [46, 16.416778178144053, 2.0638316348014802, 3.1548347896645628, 0, 4608, 13, 6, 21.72, 1]
  - [47, 16.416778178144053, 1.7733056580663373, 3.315391092916308, 0, 4700, 11, 6, 21.84, 1]
  - [48, 17.252496088469535, 1.9059513589297756, 3.5826652170439917, 0, 4802, 13, 6, 21.55, 1]
  - [49, 17.252496088469535, 2.815627131956157, 3.5676531220216767, 0, 4910, 11, 6, 21.69, 1]
  - [50, 17.252496088469535, 1.825364749787465, 3.1360123238469324, 0, 5009, 11, 6, 21.71, 1]
  - [51, 17.252496088469535, 1.9379475396427637, 3.262159895704537, 0, 5109, 11, 6, 21.66, 1]
  - [52, 17.252496088469535, 1.7904212229428782, 3.1384464669165326, 0, 5213, 12, 6, 21.75, 1]
  - [53, 17.252496088469535, 2.5659936300884127, 3.6128291134394166, 0, 5313, 10, 6, 21.73, 1]
  - [54, 17.252496088469535, 1.933864394403661, 3.4456381154113855, 0, 5413, 10, 6, 21.65, 1]
  - [55, 17.252496088469535, 2.1667424059754103, 3.2893300806922072, 0, 5522, 9, 6, 21.67, 1]
  - [56, 17.252496088469535, 1.8006851076317458, 3.428181084487828, 0, 5611, 10, 6, 21.61, 1]
  - [57, 17.872674896296264, 1.6688970377868781, 3.4494456482691866, 0, 5776, 14, 6, 21.84, 1]
  - [58, 17.872674896296264, 1.9264145650738222, 3.587357686979545, 0, 5874, 11, 6, 21.71, 1.01]
  - [59, 17.252496088469535, 1.7422317374499727, 3.447080578128384, 0, 5910, 7, 6, 21.83, 1]
  - [60, 17.252496088469535, 1.9382577560916108, 3.686093275847445, 0, 6026, 8, 6, 21.77, 1]
  - [61, 17.252496088469535, 1.6990451465987733, 3.491029060349649, 0, 6100, 7, 6, 21.65, 1]
  - [62, 17.252496088469535, 1.4540335171898795, 3.1115037828137906, 0, 6208, 11, 6, 21.75, 1]
  - [63, 17.252496088469535, 1.9527370461195368, 3.751340207042597, 0, 6316, 9, 6, 21.72, 1]
  - [64, 17.252496088469535, 1.7281819737186848, 3.2434765360163436, 0, 6411, 11, 6, 21.6, 1]
  - [65, 17.252496088469535, 1.6224989150971996, 3.2916192848073673, 0, 6508, 10, 6, 21.58, 1]
  - [66, 17.252496088469535, 2.3239713890364992, 3.7046128145811656, 0, 6611, 9, 6, 21.59, 1]
  - [67, 17.252496088469535, 2.3151248330976215, 3.6148677096977377, 0, 6714, 12, 6, 21.54, 1]
  - [68, 17.252496088469535, 1.9037024664772177, 3.4170491955813582, 0, 6807, 10, 6, 21.49, 1]
  - [69, 17.252496088469535, 1.8865947155096534, 3.3607556077204115, 0, 6912, 12, 6, 21.66, 1]
  - [70, 17.252496088469535, 1.6236577147569375, 3.3657141029093314, 0, 7007, 10, 6, 21.39, 1]
  - [71, 17.252496088469535, 1.9834499856054995, 3.5322545730683528, 0, 7113, 10, 6, 21.59, 1]
  - [72, 17.252496088469535, 1.9146813474128859, 3.4134484603447626, 0, 7213, 8, 6, 21.68, 1]
  - [73, 17.252496088469535, 1.4602411270824844, 3.1627420225437843, 0, 7308, 8, 6, 21.62, 1]
  - [74, 17.252496088469535, 2.2961257611098715, 3.6911606288943823, 0, 7419, 9, 6, 21.48, 1]
  - [75, 17.252496088469535, 2.121865343805708, 3.4906844972698, 0, 7515, 9, 6, 21.66, 1]
  - [76, 17.252496088469535, 1.890868812478167, 3.265815547781622, 0, 7610, 12, 6, 21.6, 1]
  - [77, 17.252496088469535, 1.414261088839318, 3.222558594965539, 0, 7711, 9, 6, 21.5, 1]
  - [78, 17.252496088469535, 2.00189133124171, 3.534388968855346, 0, 7811, 10, 6, 21.73, 1]
  - [79, 17.252496088469535, 1.801373949470707, 3.5045271070752015, 0, 7908, 10, 6, 21.78, 1]
  - [80, 17.252496088469535, 1.344019377634219, 3.1328884746697714, 0, 8053, 10, 6, 21.87, 1]
  - [81, 17.252496088469535, 2.039319120623387, 3.386232883895411, 0, 8103, 8, 6, 21.64, 1]
  - [82, 17.252496088469535, 1.6717703484789652, 3.0536081340069168, 0, 8223, 8, 6, 21.7, 1]
  - [83, 17.252496088469535, 2.3389484232581848, 3.4441078111177466, 0, 8306, 7, 6, 21.69, 1]
  - [84, 17.252496088469535, 1.864894775820655, 3.2237033028662343, 0, 8409, 9, 6, 21.74, 1]
  - [85, 17.252496088469535, 1.6848961004149812, 3.1596399908720167, 0, 8519, 12, 6, 21.64, 1]
  - [86, 17.252496088469535, 2.153560204199951, 3.1831255249307495, 0, 8605, 11, 6, 21.8, 1]
  - [87, 17.252496088469535, 1.677520524876999, 3.055626064232383, 0, 8709, 9, 6, 21.75, 1]
  - [88, 17.252496088469535, 1.9550608268228322, 3.2427266413136038, 0, 8810, 10, 6, 21.72, 1]
  - [89, 17.252496088469535, 2.0482572195505337, 3.5452382795710933, 0, 8910, 9, 6, 21.63, 1]
  - [90, 17.252496088469535, 1.9353661932102053, 3.2333935349204324, 0, 9000, 8, 6, 21.7, 1]
  - [91, 17.252496088469535, 2.0178105305808023, 3.362406097724875, 0, 9100, 8, 6, 21.71, 1]
  - [92, 17.252496088469535, 2.2179596504512595, 3.3470205819024237, 0, 9200, 8, 6, 21.62, 1]
  - [93, 17.252496088469535, 1.4475878113789866, 2.917231568798356, 0, 9300, 7, 6, 21.76, 1]
  - [94, 17.252496088469535, 1.6776275205055455, 3.1869318378003713, 0, 9400, 9, 6, 21.69, 1]
  - [95, 17.252496088469535, 2.0031765792748435, 3.402494910425889, 0, 9500, 7, 6, 21.56, 1]
  - [96, 17.252496088469535, 1.547689844912897, 3.0012054548228124, 0, 9600, 6, 6, 21.62, 1]
  - [97, 17.252496088469535, 1.8442461986642522, 2.961520343635819, 0, 9700, 6, 6, 21.65, 1]
  - [98, 17.252496088469535, 1.7539433670706905, 2.9516375154351513, 0, 9800, 8, 6, 21.56, 1]
  - [99, 17.252496088469535, 1.6302816229709318, 3.016458460579489, 0, 9900, 13, 6, 21.43, 1]
# checksum 061b2ca7b905bc93
