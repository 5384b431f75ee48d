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

rng: 9453162399550630977 15374539759695785222 16135166487954404953 7984929050114310407 13188514135787564585 15757558398381097960 10350812788978878641 9520620888384796712 6097446315823294095 17187113324290862610 2406976647936011812 4126279480602572562 2995068384073999401 4835158928663211193 10835114962722613069 6089048941830774206 7412521840571534833 16277463468334492487 4527067410974923709 2062432702990177572 7992596807249678709 17184679356924430845 1061053060327788269 18068745467319463149 2611274905034833669 7255570430605762890 1881823652416095317 18353782369461833324 8799631274422560441 8023008096675937804 17332656059459307264 2634089683700090285 2230258135517753427 3126976845854137917 17459862835221434722 2911228947081888652 17640396078022319901 16228499192947145269 14634277043698548905 764066503329384549 9321156149826006151 9604464017039898657 320449757386022225 9304841298063249198 3440988223577723119 12179236043114192482 9167205183148634587 12971430973348932089 5999923301967897060 3505604440638061105 10489751269818815488 8688346079384595203 13308192184386246706 3709478071837204222 14110038218368136895 13545434572778134031 7498436530636969581 11563120513517683641 3728249179054867634 11640293136268282223 3662887132505779406 17742891379558593686 1805817861000935719 5225111860704306099 11195501820612140255 3980504285363994441 12188364873879112598 16604728036900065851 17222438373674172001 16743661381278874748 13323051788140630366 9266465466021597754 5068570233430631402 3997119135687280943 15914423052902377569 8305885522911530617 4735359059910427829 5811565704197456903 11290028480630078334 15558688701007870393 16459702680847988864 8612505516673568238 8411360685382977187 13284029253640363545 17830603280005774184 987612960711762536 11272152556558480313 2938720370875647140 6810227039577132127 13434519670661770686 12195046433781788159 5289198667454342074 15782287459303239642 3379858931926275880 13064240962785752103 5222731713761327562 11675890216004748561 14677543151267283760 3567561003970612994 5531785873096996969 11759719466896156259 15396141989867404468 12674290261996041950 20606612588087196 2163187254031903985 1270395973267266656 17136250625070907927 14373028863602747349 6665029413530403771 16749638108701483512 7069268721094009875 11922972422516984242 7151608051431825462 9747527410876189916 1725652259145090634 9975011186824859250 8863551727222932695 16769112842738208084 15663267963526229346 4130208381635751102 18200061338038260010 3608803929810632413 2784968894020742362 11673277018724673962 5903620696328682127 11768867804788330047 8476102142829597145 17788010028454835946 5071053239825988909 3844573207259130045 12514059577427289330 3203586179098833543 11767408217955684793 12094646670509777422 18358678194680720594 16033741423242618355 3390652210081464699 9631502749379447767 432892671546257325 10087954271943735882 7910821533630438666 8384184425300020196 9353090399825729523 5698661443165535464 2205576511774185439 9836580631057885542 10965737584209582180 7723079485489518037 512014522443032997 15201264937602939955 475987926483358401 5885306868384590859 4472726117178459276 8444642474887493412 3800036667315221258 8266421231000305052 16903645927627395855 11733872155524327565 18049605915878070336 7790770375112203673 10452819450264760257 1465575436429875412 17234980636456512932 13498202365297346516 617077526967665567 6565768975152447319 3203200570067902456 16299587887053136549 11517534584036772933 10927838929495315918 10429772986334754524 15155973184246354451 3022438782244621493 1355334189208299694 9131388293777269922 7895521910012775315 17823187580375703572 15052098265396447181 1497678073713048936 7219903264945704356 6865766735613695695 8007159027811046440 16133484128903727781 4919140891285248768 15796137574418934722 3644385020156501479 13198444557036504559 7653219823385329518 10229723875005578037 11227176504712397134 727752644409774568 18084282980989443582 15347244296444955530 4199372479588353386 11325130404496483275 16165159521524292101 15722763657077517728 15178501311488249496 13376295963122319782 6515347923854101647 15365314484435305173 12392080549243476851 14499014199588706012 13250192671100644219 9597812255732144368 6582915828780195820 10827926526771479553 5834029817454423855 7605033588419940416 14883115409658316560 1131555366323188643 10213727955617119563 1111650062916280307 8458067567920050198 13961005989532026037 10750730122787721583 17036205402040191084 11879664444389581238 15531027324858744660 5737830889387764998 8627302688672079009 4639567855367679792 17642885690364706886 15882122854298196637 7377607172319649367 18357882628498603265 803875173591361790 7047317737644239671 7690756157357973894 4191748673674977339 14482122013384597915 17951449127950322427 6041648783375917387 1024240434632730508 2847910609845425713 17241906290561549714 16808143769219769725 6093200909016720919 15493063449694959723 8701280489583686542 4140726252693054335 13279425757926862935 4877903836926487337 4882936967627558395 15426138297387800421 980841187657261789 11656430729238519545 7270647300955146881 4271098024390186541 6938036100829434673 15796508917417570044 13119608509474924087 9236121866104664656 4582735333986479246 2459611792660805436 13758168297290446177 16714410289802793850 5679809230058016399 4329204257049762145 16631324475876197428 2260729021590444950 11888554172790307564 13768364854396705743 13410036548488195207 2282935207032532795 16041813918734868745 17201117501104597818 12474539406911232239 13352943945440111450 15101499659191201780 7282887272429787849 12711448122947604386 9782702440589795929 13894718276325423627 672468540681015151 1726037199591558805 11015721451696522244 8635659319860993996 17056539522792947437 14150350943343808439 10962359823793133434 17538552164686996093 11658537096339846022 17050177849646656105 4571498945830566129 15501878497630463461 4093049549657857126 10934320426703122136 15468757631000828425 4726641181090951035 11864743329365767239 649949641243025816 8884920450250692455 535773453028393427 17305288126272179828 10489203882773148321 5919412594456979864 930070168719330651 17840862353423559429 12371750712329451545 14580298581456641759 1306952923051154509 10780922506999560790 11968368444432105735 10748663324491080852 3664422345030765275 882565223409353358 11617662429719390540 4486221641176647658 11852497613636680682 6108000949074089178 12887880472554017365 147
next_genome_id: 10100
next_species_id: 17
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 10, 16], [3, 12, 20], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 5, 8], [1, 5, 11], [2, 5, 9], [2, 6, 7], [3, 5, 10], [3, 6, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4452763315936519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8521083530839753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.917153141680139, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23831759657208385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.1281921999218545, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7885278897874068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.288874500087746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5761016748963306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4026944414516368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4730885369084961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.178323657579174, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7418020699083931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.889819076596927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2397098401989911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5604982801890406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2761078827929604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0952434938345268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.908977049959952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5159340103098997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25018717043334593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20740424141703717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45165699398118997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4794055603195488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.599468145188059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.167622738860956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.61464911514986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4501404730873494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7619807273748634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1662550156284868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25018717043334593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0491881793708056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1286353162741687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6012604837282858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27252079056662537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3712292790528884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.5872068342531085, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0919794407972736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4441718847963304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9339772435916365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1536547848192362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.396568118835139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1016083183690997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4307781095944643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.334680255154951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8117518625816518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8367062740863975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15116337304780536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6862994475437163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5493514740123908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7120015607855603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.256849054688807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027961269353757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0872795286770662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35377152626482405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5493514740123908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6189305055791197, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33784279827367686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7847475726706139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.571240389614762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7231297166637163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3988743142523443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2115283396302845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.281694852216494, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.347973978305694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.748384259003841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02919168846407061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.106976869049617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4168549469392482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9027943048625252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.040223492313817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2397098401989911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1219127850156563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4730885369084961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.4522607512230437, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5159340103098997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22320155409315134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28992019886248754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0250518398534485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.034141997331285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45165699398118997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.212268369286229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4504366185668564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0590037343179506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.453837091759497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8638575349731137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059313261348159, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.384498269824497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.093539909360164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7755921445534535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3434621290678845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5596846001331495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4617398420774218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.909867797333912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16556447345781988, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5761016748963306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31339829659680285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4026944414516368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4730885369084961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7120015607855603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.599468145188059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027961269353757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8468467675128102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7207341525274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8178316563870194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5751911141105638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0424541256160849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.411931849821536, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6178652392187387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0646625249854307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3757651348117075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0435044573043704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6371196889018007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4123166922879946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.821832148489562, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.97899590228834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3873944241240364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3428737583246111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4026944414516368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8178316563870194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6328650863023031, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.411931849821536, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48969796232828045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9246750577791858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7599784927657601, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35048111272229177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7418020699083931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1756699839255385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5604982801890406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6715493621545834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.889819076596927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2397098401989911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1592050112521013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5604982801890406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25018717043334593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9246750577791858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0952434938345268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3560882433043076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.379250876938564, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.095883950654745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4026944414516368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9246750577791858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9443617069449124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0644603855552146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0200200552748964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1059281889619588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1036158918218455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.185797258344733, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0616692353139656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5853615825814156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19986645583634446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9305833799200247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6478960845144934, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9271470612742965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2228632710796872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6558402268579095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26964408054608513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9339772435916365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7872883652358229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1536547848192362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.851796762749137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.33502015245559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41985845748017936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5748882026481081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9246750577791858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2906619342010222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.396568118835139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0582499308864273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5954451724726796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0098358041511637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.066397924844878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9569327374246861, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6012604837282858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4449662790345805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5827997322922478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.459382155251781, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5793573868791981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9491143026152917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.394699825450956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6012604837282858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8389002676899282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9814793340450767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.6675897080132565, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.312011957313899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4504366185668564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7037795304308507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0061442973677979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.778916576023772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6184216952555768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8638575349731137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.411931849821536, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5100063435594766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4006789385740238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3885967448703336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7591599674551761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4517418353361516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.348255065613249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.824441148635648, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.492235445300397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02919168846407061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7464904653172497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9787341778954911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0985444560808357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0616692353139656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8675736229848854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26462086565002635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.533624235771117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.859716186877016, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7639398614108226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7971882423986979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7831191745593258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.334680255154951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.622556977711953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7639398614108226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7971882423986979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5493514740123908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9572106050763893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.722347827383702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.28884076223195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6012604837282858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.459382155251781, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5761016748963306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09272454635936822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1842352913174827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4730885369084961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2897529017256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.285247350063071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5600692403386376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0929557853843153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40094638877370997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8389002676899282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8577004398850233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8684244137495417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.887345155125134, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16301329625934868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5543882477257873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9400086398055327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1572524326516564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12673325095779386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0146802960335957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5493514740123908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8845958399462917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2871115563112743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8848482643636659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4520453479332351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6788225008680682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.067789601279529, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7690791736673432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4504366185668564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2882213175636497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5705490912868467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3937922464572746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8638575349731137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059313261348159, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.060081636158559326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2882213175636497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6651361322577451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45165699398118997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4794055603195488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.189473155722293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4352630227592169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5954451724726796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0027134859655087162, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05623539295741775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4475924037059005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10340341448976309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.359276711186521, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44452838138004463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3118947916369015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950494877748155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3374145508865548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42200064187057607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0438280225855947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5159340103098997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.596933597068137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5134506045296177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4794055603195488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6478960845144934, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6681675634451384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.074711195183044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3873944241240364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5819882742739853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5174440887672566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.933573120951479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6756021709105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.411931849821536, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7380087990296653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.216910732457937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06444311732118779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6756021709105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.533624235771117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.293566505072071, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002760317958805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7100978442291748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38874106955040694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1661627559403387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4014317949896864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1345375893563765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6756021709105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.1281921999218545, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5159340103098997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2969773588968999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45165699398118997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.424857075038533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.167289985237459, enabled: true}
  - id: 10055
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
      - {innovation: 0, source: 0, target: 5, weight: 0.33627373844967123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.029942182324064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6648459833686156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1662550156284868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.047536047633359724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9246750577791858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3525703489466794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3560882433043076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3873944241240364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5717559209012275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3353609319633586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25018717043334593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8178316563870194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5190239823482283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3560882433043076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2876845361662648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6107208082380704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7207341525274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8178316563870194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7175125958302593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5277193647111595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.889819076596927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0325100059922006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0616692353139656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8675736229848854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.522009706622607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.908977049959952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.392593787705353, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5159340103098997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6072368819955507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06090942915572223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4794055603195488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28591115434320663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2882213175636497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3425519207176555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8064880924523097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3772643124030304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.459382155251781, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2228632710796872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3272750910467881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26964408054608513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9339772435916365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2752249968835163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.248059785019715, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.099763238453553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.401567123918349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.908977049959952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.1281921999218545, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5761016748963306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8848482643636659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8458923596069872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.1281921999218545, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3969733337952128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9802015947024709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5443324023225167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9780988750640285, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.599468145188059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5819882742739853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1386599086526967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.411931849821536, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0646625249854307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.396568118835139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3757651348117075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4843477917540069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6371196889018007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4123166922879946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.028450050682926664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11192499594455718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.33502015245559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.032959107784053754, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8389002676899282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1534796344384137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6852823839122094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4026944414516368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9926044519701382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9163485596084775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2228632710796872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5756563013081357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26964408054608513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9339772435916365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1536547848192362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.185797258344733, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.554757128742035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5895388279882712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26964408054608513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4882574555231365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9423802575596647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33445580977541073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 1.3425519207176555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.494453160785326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059313261348159, enabled: true}
      - {innovation: 16, source: 3, target: 10, weight: 1, enabled: true}
      - {innovation: 17, source: 10, target: 5, weight: 1.378499507545386, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7418020699083931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6178652392187387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4126883109599466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8849819611407521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.683041114995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.307493861260373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4123166922879946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.908977049959952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0298729014018788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9491143026152917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.33502015245559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2135947749366941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8389002676899282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7175125958302593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7099679368418178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4452763315936519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.917153141680139, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.212692239184329, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.008419185618784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5536001819393013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3374145508865548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45165699398118997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0925225129899998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6363119502889467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4811824112847884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6601824120243038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0691134253291072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45165699398118997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4794055603195488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.062116716080056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5954451724726796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.27848556906146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8237753810229114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017507178888278685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.461334828775767, enabled: true}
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
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.489459004358749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027961269353757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4452763315936519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9776104819758733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6766190781279666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.1281921999218545, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.334680255154951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19346683573305712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7042858318871792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7971882423986979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5493514740123908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6478960845144934, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.256849054688807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027961269353757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4452763315936519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950494877748155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.917153141680139, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0438280225855947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.7404644784940535, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2228632710796872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3425519207176555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9339772435916365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1536547848192362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059313261348159, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03807858250977114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0646625249854307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44256508879087175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8848482643636659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0435044573043704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.917153141680139, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4123166922879946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.248059785019715, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2562451932575114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39351936631673357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.052468546240943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3374145508865548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8613260428696796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7971882423986979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4794055603195488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.00252808744378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0590037343179506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13410254572491276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8266488066271963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3712292790528884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.7227292295677525, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.689863421508088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.396568118835139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0582499308864273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5954451724726796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.019775894660394817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5447841571925913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1529906909173115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9460733099416205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3194468076040724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.041759694345982146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.459382155251781, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5761016748963306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4026944414516368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0727887173732293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4730885369084961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8870707454688649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0536452608905584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22254577241474238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4322590610067542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.628223751900834, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4238246315907188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.297387523615124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3493628654327767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5290524512920416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7207341525274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6629388447237474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.819384526412918, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0078621814883588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.419344825870742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7207341525274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6560040952670374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42408946942495895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6552377681038957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6012604837282858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2661292498720647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1956023862500189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.459382155251781, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16301329625934868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9491143026152917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.33502015245559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22493692221094896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8389002676899282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3499961658456343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7175125958302593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.18338056656635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1662550156284868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0435044573043704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8369130210947917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36360435650886896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7852710387663351, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4128764491095631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33409501461187463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.445006563886221, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6478960845144934, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5794790820139245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3970998192744188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25018717043334593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9333677872244062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.127228226704895, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.75231968266908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.037986079634205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7558427903168086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1662550156284868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3560882433043076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5184966056217799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9491143026152917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.33502015245559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22493692221094896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8389002676899282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0210301422533712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0616692353139656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8675736229848854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5859099466303694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.003602705129942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.533624235771117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8398025038835444, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 13
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9987
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5491459214210366, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.805655286653595, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3124508780646562, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9321467399234539, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3425519207176555, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6716521041112042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1343
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22584129110904705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8526286167077693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24805940804822146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758544837829232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4723500741529717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34954512914472946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28707145231447395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.635641190579717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2656632569041293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1724693972994862, enabled: true}
history:
  - [0, 0.03733964844288183, 0.00037343567706376755, 0.0037152441818626945, 0, 95, 1, 6, 10, 0]
  - [1, 0.03733964844288183, 0.0003766974163056648, 0.0037150615083077366, 0, 100, 1, 6, 10, 0]
  - [2, 0.5434197621139265, 0.007518544618661661, 0.05654997368603064, 0, 206, 1, 6, 10, 0]
  - [3, 0.5434197621139265, 0.005781457803659063, 0.05414452987594205, 0, 300, 1, 6, 10, 0]
  - [4, 2.800225004386381, 0.041559388171045326, 0.29287474468351216, 0, 488, 1, 6, 10, 0]
  - [5, 2.800225004386381, 0.04524675187423347, 0.2912071485381407, 0, 500, 1, 6, 10, 0]
  - [6, 2.800225004386381, 0.030892833391264123, 0.2791703037020326, 0, 600, 1, 6, 10, 0]
  - [7, 6.8151166183252565, 0.17276848613613066, 0.8067673852018672, 0, 741, 1, 6, 10, 0]
  - [8, 6.8151166183252565, 0.18973307421085536, 0.849802375409365, 0, 800, 1, 6, 10, 0]
  - [9, 6.8151166183252565, 0.17515158782095175, 0.8654766390155086, 0, 900, 1, 6, 10, 0]
  - [10, 6.8151166183252565, 0.2485230435072115, 1.0771019715951897, 0, 1000, 1, 6, 10.01, 0.01]
  - [11, 6.8151166183252565, 0.16994116939945705, 0.7736604591128015, 0, 1100, 1, 6, 10, 0]
  - [12, 6.8151166183252565, 0.24783552561621863, 1.0019507640940248, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.5093367610091962, 1.6530444546474763, 0, 1343, 1, 6, 10, 0]
  - [14, 10, 0.4702613606804025, 1.6455675917679413, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.34679688554669524, 1.4554574191220442, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.4765328268406228, 1.3267714013971066, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.7055801285476297, 1.5599845948901363, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.8228850357364064, 1.8127094303045976, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.7705581698043725, 1.597524813412649, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 1.145928660740784, 1.9907395330428832, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 1.0696293839224251, 2.3033070255846666, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.5561441606045978, 1.3607243386207148, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.9637419999585245, 1.769315963915796, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 1.1281312971954303, 2.129751609876585, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 1.115123611835203, 2.0311499323563664, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 1.5813594981458237, 2.850226462820212, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 1.1091207204289604, 2.3528899724266514, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 1.4971839410393328, 2.5632569116090416, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 1.810483433621186, 2.674371683015042, 0, 2900, 1, 6, 10.02, 0.02]
  - [30, 10, 0.9184383174001347, 1.9466534261742328, 0, 3000, 1, 6, 10.01, 0.01]
  - [31, 10, 1.811508587390796, 2.863825522243524, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 2.0991473871557784, 3.179463035102861, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 1.435915808712229, 2.4960988788382927, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 1.3539346362971787, 2.6892491635899423, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 1.5775867725778971, 2.6505937690533528, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 1.725264544236963, 2.814060633373708, 0, 3600, 3, 6, 10, 0]
  - [37, 10, 1.977594109717941, 3.0225067636469802, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 2.0454218828738426, 2.9757249495147597, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 2.2148257678394017, 3.1906854225286403, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.2617999314504456, 2.523130382758752, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 0.6006009906841776, 1.490150502058069, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 1.0694026164910673, 2.021286257790026, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 1.7793316494485532, 2.5881609089644964, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 2.1223803087711106, 2.8299119449941896, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.1782953865235894, 2.3224224142384178, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 1.583317037999526, 2.5222522069325555, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.9034873962495462, 2.8591433334157714, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.6207242763555525, 2.743260601639203, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.6682014470064077, 2.6078134173174474, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 1.047706939374199, 1.9353882391961763, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.3435290218112255, 2.1320366092174785, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 1.9178297172951724, 2.841690309240209, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.582419538698352, 2.7414031849069613, 0, 5300, 2, 6, 10, 0]
  - [54, 10, 1.5557133066387785, 2.594277484096459, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 1.614924927037325, 2.9745834878957296, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.2657053079394773, 2.3861264298607714, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.025309126334379, 2.9800120951391986, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 1.5689587277121206, 2.8605534416130767, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 2.381590806423352, 3.2834789880126416, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 1.833949642090504, 3.1428800540738355, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 2.486321089675319, 3.5771016229078856, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 2.1813514329162884, 3.301301779822043, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 1.9581004628508882, 3.1683509305545567, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 1.890904313291733, 3.2712808262728195, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 1.8609602503159937, 3.041117423361655, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.377400445696228, 3.52960574761461, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 2.191575831472433, 3.3858684871259572, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 2.7479833824051916, 3.5687246001981334, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.486166521435227, 3.5012584137289506, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 2.7785172951436987, 3.82186032829366, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 1.551751978490198, 3.058843143227145, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.9218283446224607, 3.4653741917586944, 0, 7200, 2, 6, 10.01, 0.01]
  - [73, 10, 1.925587076487349, 2.901543565773064, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 1.262471645017386, 2.558023033119693, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 1.010427698385602, 2.4476366887000904, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 1.787953296157315, 3.095730240096053, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 1.2131922446784207, 2.7833689012888954, 0, 7700, 2, 6, 10.01, 0.01]
  - [78, 10, 1.726167941251038, 3.010225947069657, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 2.8010915530962426, 3.8018133159249468, 0, 7900, 2, 6, 10.01, 0.01]
  - [80, 10, 2.326284470903447, 3.487891646392263, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 2.6189229860216825, 3.760022098892884, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 2.095286024757737, 3.5261556474259788, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 1.8252893031769672, 3.3393379182338165, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 2.347405036926707, 3.5112371338334314, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 2.156599673456571, 3.4352734639954727, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 2.545678786116178, 3.3901698762582693, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 2.2818576574013743, 3.2868156032997216, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 1.5953050530030213, 3.083663919982307, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 1.6481623363210962, 2.82428794281812, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.548789396168733, 2.9181724867580807, 0, 9000, 1, 6, 10.01, 0.01]
  - [91, 10, 2.098378744854394, 3.09600688233413, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.7485192084327976, 2.9110449381173464, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.3925408921473195, 3.4056423111801015, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.3060936712774462, 3.411887993957516, 0, 9400, 1, 6, 10.01, 0.01]
  - [95, 10, 2.4928420440333308, 3.4474825811960166, 0, 9500, 1, 6, 10.01, 0.01]
  - [96, 10, 2.114495653261415, 3.327266468425749, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 2.5127413648345356, 3.767626320231812, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 2.0669122644552873, 3.4363946530956704, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 1.9414191807482086, 3.327078099184884, 0, 9900, 2, 6, 10, 0]
# checksum fnv1a64 9c9bc0a7324fbb83
