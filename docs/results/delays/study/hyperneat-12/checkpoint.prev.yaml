taugait_checkpoint: 1
generation: 99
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

rng: 5770332720453577436 3086893310478941610 15491749731933517258 7293756160527450735 12043554775524250169 2873201071712004785 11879164565370679487 14572900789370161621 2015088613331368012 12447377687062561642 13556080085619557796 7148272191070535218 926632731699137918 11060892768658025035 15338518098151497941 14493801161906759158 642612810520779674 13609423911013496951 4167972033117137081 5577963415013061161 11243952304305107474 2116906228593154255 8922306177642520042 75298099024821211 13642243175135041134 9617801198332306946 1961290692751343692 15857641866471733538 14460258663819047068 4427087138127919196 13536436816516252851 2218920822059262569 12901690449145019599 18146155211712704358 13568621999026005987 15889246961519817128 2980136962853675828 4639599681393043714 12018131898328834994 17034899378041485889 6765663442371795220 12722742936431209969 12357887577911158817 7036957534899138124 7745108832936131976 16126125510090025144 13911539759700908214 15786931908725407188 9250027199019782158 5240194166231425822 13908766803680890980 3013567138641676444 12660524708722728008 5103130896209366407 12843563826542909460 3332952180035374424 12223260090394268482 15364707403846318294 8842835838235976091 12319960254006445306 3120821704183396083 8611156460012353548 11695633527890997697 7914425549858316705 3537346553785032732 5233975893623641447 9812222730292500862 4574202447494182265 3744538456654101104 3190895379063260355 17825339510358343588 12950797790213035692 12761368839723339585 4496036479241201988 5122403574785877728 11114740510803200311 15681378267316959449 15153458255528657633 9593471685062528684 17983543289799471555 1371697177338878979 2892039083060448274 9208063562849062277 3432123177112334858 16419004377555790573 12868553191900694959 3982617249961947336 938883259571384863 7369242795579173822 13441220496305114545 14126435729681419122 2053404190742421402 6591730156007143112 17253391337110303157 6345589605708066653 14764430814945316246 9907742843352704135 6438076454884968312 14464839282803801099 16574034561663017510 18114982073479468587 6403219670387194070 2052975634636432549 8123403323183352625 3060513993879083895 9097302325871621016 7091331592589772757 10444473261978295246 4353552696104893947 12680246391020489250 12276564851193774104 14891691549183731484 8919722442833872029 4941908691038542072 14315981114815182696 3244981538874936905 5302878669210284252 6710945336381269663 4708231964053075978 3699489375003593358 8322422808169171870 14400631551115297258 12175329203403193823 17995571574043523503 17333752327088300865 13879136155584546974 9583211475001720785 8470371777820975123 2469869505135629058 2568191864253372164 5974964004504715412 13425625948889378008 9323127360599064895 8858020876294431490 7099428803904110403 18346676958496746443 4818637066086772624 17923534611383806032 3526555077841242848 10354864046298454688 10148250984276965619 11270101892806608038 17311723454213928536 17717527805852945735 18411924572987977268 2095466458091946961 358114767531882451 4353773308682604510 12178052056325971888 3645707659263082904 4370092459091699907 70323392721681360 5910645999254275372 7435628840010911118 10215350403902885226 17824022293298963191 985064548961939694 5140544310471692892 39154939208679532 13297508520624309910 17887170616414520380 5317709886919239831 9960502625646770097 13525045170563640005 12607338193334606534 16324389674615339950 11121020780530539307 11229518906012140195 9079500022707641648 3424837263048815314 10706263280855286506 4640315124330413956 10046058643421133385 6801327662531633961 4285269965117756394 17217926276139746587 6994574678287876726 10324668688080871162 3737689740862438832 7672951279886619772 9005786038259422732 9024066248238720096 17750150154623196762 147631066993774528 13871607891451664773 15523239786274392000 1573459864721246847 4723215600839038888 10003603402739332293 15363554783226231352 9852482783768491649 11557239296917209783 12673050090762774096 3175247606191420772 10708967829978455914 3133440691571522758 16416979242318398612 5436657520632820364 16591567828727812790 5457987529423452796 2031969745994907724 9884114124317511003 12338895291995906389 3648739520871768660 6336050877262713637 8610770747360331140 18014012858315774089 13300383706763069855 12270008457003981187 2487549718260318798 9441075730601082054 12634656051668789526 3777277901399108793 13576075641270221785 12812327559481968092 15704726833193899399 14999702859720209982 15708857066602216304 1774287026946842757 3503258905790217067 6648466673141429821 16464168310672592993 9279811425805325743 12099030827733673872 15585199497102163170 1680741536426219212 3019189471559366729 3818861510322635020 16586888458606069508 2538361375741272451 10989070297325605010 2838238276700421695 11645824627786776487 17931866007813532447 2469429036282773398 1434017067129595841 6972097201936714788 12703493194580716184 16227322292398484845 11181386776208610709 4769958699089238192 769862026273826562 11802874642194824108 1202254394223596064 4152361170320095658 16439316521552257215 3270339809075702072 17133700684566982809 16030032946244387945 11902584078022371871 14829856933907023839 1873627835823809919 16690985427128067992 6625261908547105801 1356329491916778635 12417733848090468687 12637434788667380164 14661655421264513008 4015903998669978293 139305627159805232 12143433340417778482 16989213369973370140 1636969010179791584 13430650563897271483 9360689953655411741 3664992626502503480 6073985334134432017 7610534337656770424 3414544159561816392 17484765210852517023 2119931072590450958 12578880834741458696 1347664946978929470 15706492556376906827 3246629207763592900 5492758188184281602 4993885009725789380 3356966090145447698 15830939090260954962 14771631916352312584 1588630859234602970 18324267356766203205 13324100708143846079 15597265766675399907 8745954603243498264 11422160298104680576 467720961582780174 14743665471496578194 3016436112015229725 4754712077583366550 917456560808647476 8666167409544785520 15122523622284015188 8229386255010600022 3762535767224843582 15900246771647634366 3082245729330317534 14856742251379416173 17850811640561795381 15936129850031424681 16849000450029579070 11876158196043358336 8141125854021110208 4684893879551829126 10398255758128097654 15092471702416237706 5335833533857540135 16405343970508406560 9763569684386073723 3835184747789655646 11055143268342844624 9950639308639770521 148
next_genome_id: 10000
next_species_id: 34
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 13, 22], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 12, 20], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21], [13, 6, 23]]
  splits: [[0, 5, 7], [0, 6, 13], [1, 5, 8], [2, 5, 12], [2, 6, 9], [3, 5, 11], [4, 5, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.026847768274127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6646633332959934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6634227681082083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5096369349404974, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4374922995019691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.020900693386841807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8722750950776399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.385363320459625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782361774817095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07239411776412508, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18734570340613083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15911603101453076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29982292903971375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15386630537936957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2529853665162682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11956365682640643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09372789233539108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8455187748044536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031061180537776414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.115638985329783, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0641891746253814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6575652180643421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9206654646333852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35763177891856585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.918297172416549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7244851557252772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8800657410476724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9892583746570831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1035230121802553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7390974954676084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0372153124561911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7871614353735998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.365582673915712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5150782432601563, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7492928061983213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37310940742619947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.963273205401045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.266985552515889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031061180537776414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7798578726046071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0057915229525909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47622231280136795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11383466278246315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2128495458455284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321033462996526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.885092509210636, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5015434308287414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8909407936267868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2633948074688295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7126739961984208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.116545957453141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10948337278708645, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.501072603875244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943677259729383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.184433979919561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8965306397403525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.263491481932124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7431618200801338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6016499932164237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.316888983056452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11010154174501757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12147143986333786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3898284322403037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6657382490324362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7310787918465491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08539093363590466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05161892132277013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4195863979489077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45350546843200823, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7492928061983213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31308282927659326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.963273205401045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0518918206643644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5626987074099228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8063012884182986, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.705884245238049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09248954837186907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5382304327568252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7897543337541235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46889418788853265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.662822809904841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3058659403493845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33590737435239304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7234063867432042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1827847937161371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2213756877435378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6389818859339974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48079075232485047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7073969524969597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.235372321110151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7399252752611832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.69032159910434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3887998000217987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6598087524028909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8631961770708515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31308282927659326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.840426581283579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9206654646333852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.088823498053625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4125639783962034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6670265640305743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.17126547185147, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4408113793762658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.235372321110151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0330823038215986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8831871613237958, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6376518454955302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943677259729383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07341563966351783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6598087524028909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.121644611939816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31308282927659326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.963273205401045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8317372552899017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6738380767825518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031061180537776414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5711300895607858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1495631839280946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28510796030678665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45890848727144706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36206917165828734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6244705219454219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09702708425834206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6671799649903698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3391316864967365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1307455436849083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7118928887846279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8091267409837166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5450431484888807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5501588851202392, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.69032159910434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32276333969864957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5965231290831536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4132223005492304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6598087524028909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18388210977865876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07707427257262772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7958830627118112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0682994481959662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.232080521687256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6482124001242019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0518918206643644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2662795100021496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.331998023529966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6389818859339974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05900212791758136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2490140351795356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0056531299038445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.643572411006674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7349554210689508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4757122559255439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15671788769938105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9651538181128752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.031437162304076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8586618028666148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7914439976890768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8445140147767991, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4016337884178375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.191582342730807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08562831506551594, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7272395223304056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.035713422212933776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.055304426832343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7871614353735998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0877674058911535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8319114965950957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11956365682640643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.41039787559485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5450431484888807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4652263243541894, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.076592094145878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02919769265285066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48398697380259614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3345246324325307, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5267285710797079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15353637862312605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06451519937835654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20805589987203577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5814240091518053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3220180099316796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.586460541906742, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13208088802243756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49690855406124523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9480688900442927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5043817541377322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3345246324325307, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5738498455895162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6452420221494517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2077287489343118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4288560987308445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15000800454947244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25496452638799094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.276839017970991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1035230121802553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8282865023149447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7871614353735998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.135613030238673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7067720879927055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0966534782815023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22271194742510336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05161892132277013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4336408449746638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6389818859339974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7958830627118112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2853886090578435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.232080521687256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.816976605705692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4374922995019691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7276718938647115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8942335499966899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22594987813894765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6286116582560706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782361774817095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24217376633151505, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.438869393785625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1646662795793048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5138468111153657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.244764521121877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5668587513041865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05266265144719623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.309647695685708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3977716668499856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1511542778837622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7184790708912987, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7492928061983213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1978976745616547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4087039101880654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0518918206643644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2662795100021496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031061180537776414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33518965903144715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7163525609786534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.232080521687256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6482124001242019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2128495458455284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2662795100021496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8467574950304131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.263491481932124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48966268010065117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9704618180588229, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8377713657869944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14026597044695568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28510796030678665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5211710350315802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.69032159910434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07405492050432927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9498937639396674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.777762512788055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1691986842957611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5067873852529214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0641891746253814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4951565244313132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4913056295206483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5076822066650517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.263491481932124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5814240091518053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7244851557252772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2574271871290525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4757122559255439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8552340202141284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8586618028666148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.046366018504410134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4800051201027721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1495631839280946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28510796030678665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3722015948569054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45890848727144706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8467574950304131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7763514019808687, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5459554823801107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.032385917055384086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15353637862312605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46615913892012545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7784349719403098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5814240091518053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14487898254039477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5906741409403455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3345246324325307, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1871053178363535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.062821430740649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49527201012808386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6646633332959934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0859831787317806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3345246324325307, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.777034629510534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1548991466978515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08217040892107053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943677259729383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07410020968234396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6598087524028909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40825110674360854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7492928061983213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31308282927659326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.963273205401045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05161892132277013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43942126299901846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6695889675100528, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0877674058911535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09702708425834206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24652865875349114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5292916528987102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1307455436849083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8285236248315098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1082443171727079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5450431484888807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3929959593485532, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0893558505439946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09702708425834206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09372789233539108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4288560987308445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.263491481932124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6028481844725531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9704618180588229, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.824355551506755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03363256385848701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05900212791758136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1072073407900893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.980524566341755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.121644611939816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31308282927659326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33590737435239304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420692491511519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.760387274794962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7314406914860038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.002800544040332, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.69032159910434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114324822063618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8401104383814146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48298571423533904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6695889675100528, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6891292750644398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8056807043016555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4757122559255439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9215965627754377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8586618028666148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.276839017970991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0191191509185478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45573221589086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1882017019232745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6646633332959934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.499194154084993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3220180099316796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19681020263917304, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5270497650553645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04963387826319571, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8396960139556677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6028481844725531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321033462996526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27187354761283367, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.656484516827299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6389818859339974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05900212791758136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28510796030678665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4567823282332789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9201140357980653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4860827698201036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1035230121802553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7524915008976263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6017543186190817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.761358274443159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2210400291104233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05508334737245041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3127008880110786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18236842069331127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0017834549562403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.062821430740649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05900212791758136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8896788203840036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9105380153588849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.235372321110151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4356995954877285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1512262975847949, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7067720879927055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0824369201104701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6892308557865106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05161892132277013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16551455152602218, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6695889675100528, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4336408449746638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1569803401480023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6445830723559709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09372789233539108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9322282645664552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6704410833327725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.331998023529966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2083550164300025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.062821430740649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49527201012808386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4913056295206483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9206654646333852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6646633332959934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6634227681082083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2105260621625011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0824835061426259, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9515028504506915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8289075074135313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4354039045794069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19030186219951395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782361774817095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14163871723493326, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4336408449746638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07707427257262772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.010984577365312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5891114783222484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.232080521687256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6482124001242019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0518918206643644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2662795100021496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.331998023529966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5100908058197707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15644698715778826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.244764521121877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35000616253519873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7024935074398255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5192193861454943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3977716668499856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6808034946396289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4701336366853748, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.062821430740649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2373948175082482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6185938447127833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17031109116688847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6634227681082083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6808686734031768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0824835061426259, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.062821430740649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05900212791758136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5937921162388534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22301992832342593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.235372321110151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0824835061426259, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8566843549043764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05900212791758136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4233119808282506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2783492141888877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9541434157097353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4460049117907776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6075455791601311, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05270644052461526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1849709051603159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4288560987308445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2805962920918692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4884861735601589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9937646502217139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9704618180588229, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4860827698201036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.312903389508421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4695945238933873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7871614353735998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.303207481895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42557913060017116, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.062821430740649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42084697310473573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38034525425629084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8593779193965306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27620117880500655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9303947631122123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3220180099316796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0824835061426259, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4860827698201036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5536718874552752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.035713422212933776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2864562905303147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3937955092011998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4631517704146684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.321033462996526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1273515818994815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.999641419028162, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7492928061983213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40277477272812545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.022695857063563862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.530075987022968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7983539451287744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2128495458455284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3964037380781793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031061180537776414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.17126547185147, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3861608134412067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35034109673266023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4374922995019691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6414731135408145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28770654295177706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05266265144719623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5192193861454943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3977716668499856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6808034946396289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4701336366853748, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.69032159910434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2875086172226074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6265962981892625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5483618153728353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6704410833327725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7218044216854347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9196846685653558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.17126547185147, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.115346007241072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49527201012808386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21915606975807983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6646633332959934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6634227681082083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2102427678513343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3220180099316796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0824835061426259, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9449315166303918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021067162281632523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.374632052692798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5769050494732666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.235372321110151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3700349511847514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07239411776412508, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0219425212317443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1877157304832549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49527201012808386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.244764521121877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4951451494931938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05266265144719623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4370563610712541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6493659659664566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1253289297752638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4701336366853748, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9189620171512184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31308282927659326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.035713422212933776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2864562905303147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2128495458455284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9784093268480574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0026327703134578773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.17126547185147, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0395444313432345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12514673864930126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.030170314899209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9131069957509019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.844039965143001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9937646502217139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.142340463777001, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6891292750644398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4288560987308445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8586618028666148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6218862986077469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9329258424757114, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4407561499803396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2457785297440225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4177000683713027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6194954001038371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8310555031886835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5359459050419622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3345246324325307, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724761331149314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2574271871290525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05900212791758136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31946108005445284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8235830013998856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9334788300413982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4526024302873563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.276839017970991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7260250312414425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1495631839280946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0085191303717567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9216827612304859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45890848727144706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10322430454183884, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6891292750644398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2574271871290525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3263178260984452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.007900258895712498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9215965627754377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7925239202174004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8586618028666148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0331511784032361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4336408449746638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7958830627118112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.430096489550594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7344235168281996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2662795100021496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45912460206923866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4793740998159751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4914531743655868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2394738012145496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3156372712727515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2545244743083902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37942276036619704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2574271871290525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9215965627754377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04302171172803204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.69032159910434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10579029735234402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7943677259729383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.019237814515139007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0194763779494052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6598087524028909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9677252289748257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1786195480972779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.427003838052434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0403486524156807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2235322192445512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013421601981413955, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.512552175521295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3503070742073159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8522355628518119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35763177891856585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4591686683038283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7782361774817095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6375231503864737, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2546164216020887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5100908058197707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3092728173391996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04981881943629418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0637745615955296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05266265144719623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.578332062729307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8586618028666148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.001476259566192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4701336366853748, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725456111922913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4066503754602828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15768500428598076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14095908850337335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.068770157339812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08539093363590466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0488378814468506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7074965525481187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.709254026340453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1018706866772516, enabled: true}
species:
  - id: 0
    best_fitness: 1.8425018742987715
    last_improved: 14
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9899
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8631905305939647, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.214215767837004, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7958830627118112, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9215965627754377, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8879691722805432, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7972509859739154, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7286643968382029, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7509055534979812, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.08635225583796169, enabled: true}
  - id: 33
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9962]
    representative:
      id: 9885
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9521619664592607, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.062821430740649, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5571303513568698, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.46987663693913, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3791663601806178, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5691046459584641, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.3539595912069555, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5583616102395912, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3220180099316796, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -9.402785155597504e-05, enabled: true}
champion:
  fitness: 1.8425018742987715
  generation: 14
  genome:
    id: 1473
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
history:
  - [0, 5.601437194328043e-212, 5.6014371943280435e-214, 0, 0, 10, 1, 6, 10, 0]
  - [1, 6.036934230685391e-40, 6.036934230685392e-42, 6.006673718170884e-41, 0, 144, 1, 6, 10, 0]
  - [2, 1.3054052229268772e-35, 1.305465592269184e-37, 1.2988611917996645e-36, 0, 242, 1, 6, 10.01, 0.01]
  - [3, 1.3054052229268772e-35, 1.3054052229268772e-37, 1.2988617971456154e-36, 0, 300, 1, 6, 10, 0]
  - [4, 5.9842242436673546e-18, 5.984224243667355e-20, 5.954227943277875e-19, 0, 424, 1, 6, 10.02, 0.02]
  - [5, 5.9842242436673546e-18, 5.984225220492537e-20, 5.954227933460504e-19, 0, 500, 1, 6, 10, 0]
  - [6, 5.9842242436673546e-18, 5.984224243667355e-20, 5.954227943277872e-19, 0, 600, 1, 6, 10, 0]
  - [7, 0.049692329046906125, 0.0004969232904690614, 0.004944324312223986, 0, 738, 1, 6, 10.01, 0.01]
  - [8, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 800, 1, 6, 10, 0]
  - [9, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 900, 1, 6, 10, 0]
  - [10, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 1000, 1, 6, 10, 0]
  - [11, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 1100, 2, 6, 10, 0]
  - [12, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 1200, 3, 6, 10, 0]
  - [13, 0.049692329046906125, 0.0004969232904690613, 0.004944324312223979, 0, 1300, 1, 6, 10, 0]
  - [14, 1.8425018742987715, 0.018921942033456776, 0.1833433526291271, 0, 1473, 1, 6, 10, 0]
  - [15, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1500, 2, 6, 10, 0]
  - [16, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1600, 2, 6, 10, 0]
  - [17, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1700, 2, 6, 10, 0]
  - [18, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1800, 3, 6, 10, 0]
  - [19, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 1900, 3, 6, 10, 0]
  - [20, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2000, 2, 6, 10, 0]
  - [21, 1.8425018742987715, 0.018425127428057683, 0.18332661085719698, 0, 2100, 3, 6, 10, 0]
  - [22, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2200, 1, 6, 10, 0]
  - [23, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2300, 2, 6, 10, 0]
  - [24, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2400, 2, 6, 10, 0]
  - [25, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2500, 3, 6, 10.01, 0.01]
  - [26, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2600, 1, 6, 10, 0]
  - [27, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2700, 1, 6, 10, 0]
  - [28, 1.8425018742987715, 0.031168560790336364, 0.22184778289957865, 0, 2800, 1, 6, 10, 0]
  - [29, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 2900, 2, 6, 10, 0]
  - [30, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3000, 1, 6, 10, 0]
  - [31, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3100, 1, 6, 10, 0]
  - [32, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3200, 1, 6, 10, 0]
  - [33, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3300, 1, 6, 10, 0]
  - [34, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3400, 1, 6, 10, 0]
  - [35, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3500, 1, 6, 10, 0]
  - [36, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3600, 1, 6, 10.01, 0.01]
  - [37, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3700, 1, 6, 10, 0]
  - [38, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3800, 1, 6, 10, 0]
  - [39, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 3900, 1, 6, 10, 0]
  - [40, 1.8425018742987715, 0.018425246109495624, 0.18332659894003037, 0, 4000, 2, 6, 10.01, 0.01]
  - [41, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4100, 1, 6, 10, 0]
  - [42, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4200, 1, 6, 10, 0]
  - [43, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4300, 1, 6, 10, 0]
  - [44, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4400, 1, 6, 10, 0]
  - [45, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4500, 1, 6, 10, 0]
  - [46, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4600, 1, 6, 10, 0]
  - [47, 1.8425018742987715, 0.018425018742987728, 0.1833266217772683, 0, 4700, 1, 6, 10, 0]
  - [48, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4800, 1, 6, 10, 0]
  - [49, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 4900, 1, 6, 10, 0]
  - [50, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5000, 1, 6, 10, 0]
  - [51, 1.8425018742987715, 0.01842501888520919, 0.18332662176297407, 0, 5100, 1, 6, 10, 0]
  - [52, 1.8425018742987715, 0.018425018742988047, 0.18332662177726824, 0, 5200, 2, 6, 10, 0]
  - [53, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5300, 3, 6, 10, 0]
  - [54, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5400, 2, 6, 10, 0]
  - [55, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5500, 3, 6, 10, 0]
  - [56, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5600, 3, 6, 10, 0]
  - [57, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5700, 1, 6, 10, 0]
  - [58, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5800, 2, 6, 10, 0]
  - [59, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 5900, 3, 6, 10, 0]
  - [60, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6000, 4, 6, 10, 0]
  - [61, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6100, 3, 6, 10, 0]
  - [62, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6200, 2, 6, 10, 0]
  - [63, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6300, 1, 6, 10, 0]
  - [64, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6400, 1, 6, 10, 0]
  - [65, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6500, 1, 6, 10, 0]
  - [66, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6600, 2, 6, 10, 0]
  - [67, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6700, 2, 6, 10, 0]
  - [68, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6800, 1, 6, 10, 0]
  - [69, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 6900, 1, 6, 10, 0]
  - [70, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7000, 1, 6, 10, 0]
  - [71, 1.8425018742987715, 0.018425019396790164, 0.18332662171155784, 0, 7100, 2, 6, 10, 0]
  - [72, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7200, 1, 6, 10, 0]
  - [73, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7300, 1, 6, 10, 0]
  - [74, 1.8425018742987715, 0.018425023801354624, 0.18332662126888924, 0, 7400, 1, 6, 10.01, 0.01]
  - [75, 1.8425018742987715, 0.018425404333767336, 0.18332658306407734, 0, 7500, 1, 6, 10, 0]
  - [76, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7600, 2, 6, 10, 0]
  - [77, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7700, 1, 6, 10, 0]
  - [78, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7800, 1, 6, 10, 0]
  - [79, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 7900, 1, 6, 10, 0]
  - [80, 1.8425018742987715, 0.01842501874299536, 0.1833266217772668, 0, 8000, 1, 6, 10, 0]
  - [81, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8100, 1, 6, 10, 0]
  - [82, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8200, 1, 6, 10, 0]
  - [83, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8300, 1, 6, 10, 0]
  - [84, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8400, 2, 6, 10, 0]
  - [85, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8500, 3, 6, 10, 0]
  - [86, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8600, 1, 6, 10, 0]
  - [87, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8700, 1, 6, 10, 0]
  - [88, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8800, 1, 6, 10, 0]
  - [89, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 8900, 2, 6, 10, 0]
  - [90, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9000, 1, 6, 10.01, 0.01]
  - [91, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9100, 1, 6, 10, 0]
  - [92, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9200, 3, 6, 10, 0]
  - [93, 1.8425018742987715, 0.03685003748597543, 0.2579502624018276, 0, 9300, 4, 6, 10, 0]
  - [94, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9400, 2, 6, 10, 0]
  - [95, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9500, 3, 6, 10.01, 0.01]
  - [96, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9600, 2, 6, 10.08, 0.07]
  - [97, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9700, 3, 6, 10.15, 0.08]
  - [98, 1.8425018742987715, 0.018425018742987714, 0.1833266217772683, 0, 9800, 3, 6, 10, 0]
# checksum fnv1a64 fd9938915d75b3d8
