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

rng: 1044940814581043866 9187767598788949269 18410063227953006135 14910705824548768205 18097985404421283627 6296312711918050295 6759727929449943447 4106914138841818299 11987057224981149564 15373900946736882209 6249942873468362465 7800041109014753590 10450725861490897076 15331458385228241023 5064929018027420868 1284393278195924774 6037371690442604308 14021604644327411696 4473287357275656136 9435255994119978788 1793006397036805583 15817994103425100396 9108840719405499530 15112512727226210538 1870871043666431819 7272297063100321523 12861881838578777449 5303834974814638095 7348926076891020612 94995768401131503 3984150024385696287 16174483426221575982 15921588680230889541 14745345568431972798 12175986996383995519 17127176161222356797 5161311513203276349 4049808219478068779 7738176220784956040 10788982060070745163 10907674262811798402 591826509544968944 9243508514129030018 17291216774120228003 14927187440507422457 10886824050752376498 13018460394736891766 2838890893765903674 9592943322068937255 946707843977942450 14293637569694154369 4719312825584853160 9777855770102520618 16350885092983984223 7917822569303931513 2526793776386481563 6628765539875622010 1197685936393981311 14647764775229043008 7359904488736982160 3513735981704859031 7497613756918952255 2141387657314814675 10783739151128877007 7603647030606681593 5193622053934866839 9252412519903588970 2162056323486400763 8929046472692973675 12909399175406349710 8268329678590065339 13343312563017024353 17497350552733433267 2044314853555228944 5722409500167265230 10009744815971176514 11793093950598681908 11454094332443460515 1881546671866347446 1259791978935345185 14482070542868082412 1281980670587474646 1450155149915568397 10899469019842703532 8091868643675601178 3258133020933696977 15187002395094078698 6211990917022025768 11204789652640501083 5526877079986877126 7515485930764612780 1653064449612173958 6927909582707536430 16008930506216159423 14486563134117990339 17562915334023676709 10369722323888056359 1612811647739667222 15763422897715921181 4567682187071910967 16474276930326757976 11486058046042804329 3646813315286596621 15079002164248965330 14243008456308534457 8506919015940000535 1571045624619098155 12130258049892849717 9077574023471583145 5991186426648498043 6895940573092633407 5437045146608558803 15121295881324685100 6823189272777912244 771762387954790357 17695744622830391256 7068641682455542554 3853235127410865787 6926893652233657088 8174362759021389697 16729561279003132199 17900359211688776093 14084983446721831858 17601109474284588204 10910098101323204602 16901882473514568143 15251387629650916568 16522354193905173926 13765979816550782171 3550225850762581594 15779243743542986695 3091042277997223073 10089871448637435341 5018287483606852514 10003761882151350003 17898718694741132350 2060391905289262161 500054052436300145 10969744795356297433 18390216736009207967 8701500888500465696 10322538220914014252 18303984112073315871 2280554836224035313 4426872488149327763 14024114457436547008 17386113126099717832 17193351041359807107 11373399212188233215 13307932194938643946 4302833938090004978 795435717337770029 9477748496426945694 8424195475574778130 8708986529749720916 13121549424982262651 11025454029059165039 7895408067573742562 7882174723329547976 13467080885617430345 10502988277784776101 5948425435976096029 8913554496884948646 12790840025206545235 12761566597481803169 52414790351006107 12362203951388175251 1210794760465529150 4370046538324924160 8153073348979183719 6361561095501532007 9711556406156058368 5662462826275097112 14473060668725704688 2849976632485474831 8436841528436907613 5686080859746898226 7058586315797871830 3603147282076039879 7968850325477796768 8585002290661166089 12809969926647501408 6318250773653410413 1571909857167162224 8927441351373205968 3594299574311029482 17518817135502808524 14959469351040385459 5468247114361396087 17047323223957927372 1333059826445354170 4862879444004098554 18440896209080281790 4659965574171543898 6423592200574660220 5140568328441428310 4923349547402727348 10292782761013399339 2502680005290626577 12191326912260393182 10636055358416040771 17319621303282500730 12185901578948876096 4516197562450035859 16018133324104241684 2980818401447171110 13282476587660073511 17470817792797985257 1468072386235776817 16531072442658525915 12870459738623915802 10526435960768988596 6169739492984526874 14898619749187730054 16739242859348931844 1681408583190722129 11017579640713919929 1898680949281870027 9426495847033911218 830093662285311371 9295625425685240288 193589923689227862 5482986907225927308 1055151334475545386 5249434485089779230 14708009256738664854 2309137329341459910 13230258208495260195 17648864478496407537 13875607019074103157 12782201857054546717 17753555806282444086 2861996938387431448 12935704474699516798 12285573808036884239 4935945817622062204 4701199920173807501 5356653669940339688 1233200848669992065 10693132761534530611 1242886394112521922 17774185454815208060 6664489344609263501 12438407680322355752 10266333439696499598 1838684413954322645 11195174556779930837 9043452141914043851 4553283950889118622 7173860276284977694 2461700901193205081 16856876674250879099 1088702873962454161 5616629575005724904 18064081160971973617 4582932435702605726 15785135141618261874 293080585550909765 16655844497980418301 713837595318228575 13452624205682089016 6869512959455448411 5789999039166889585 6803633240602435040 6913665289159593455 11035449810085333800 16965171881964487298 2047654342513329488 357504309170510409 13657627553629635287 14702470792618841068 14440030778159163323 12677686625015961486 2039407509760905593 15745246601976389944 9457882016152450338 3279343480774004457 8484653558973961020 3679215801207594758 1081443312514466086 3222809705774524263 6656152559055657402 10836316689857258196 4973435305404814920 1439882661961940238 8002108785540136379 579630779264507482 5079229303004434589 373030116948452494 6166684803111546777 17462199098561155013 9863328759973798994 7899307356016945832 708049055553322248 2684827266051640856 11830557713820469604 17875239144471433803 9198684046285241109 12971141695646799358 6811661564795467840 889311409063699397 16971803047962848268 988368832619373912 7330579886296432787 9832258700601792184 1950687241552952277 6602349547335794804 8580837297634365680 15692318391329429174 12174320056532560487 5234052851723266824 15746932580906699318 278
next_genome_id: 10100
next_species_id: 152
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 8, 23], [11, 5, 25], [12, 6, 27]]
  splits: [[0, 7, 9], [1, 6, 12], [1, 8, 10], [3, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005929719888613266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7533395430136627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.174103988970625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1546106644384744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0123672118210316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1581536056862816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7483959184613351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5573006310370836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7890448722289194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.626223849732937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2777406603029606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114500837836034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2294654928773525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5599081246297994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.654733480319705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0374063895615986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.634626523866936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5659899278569405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48749445777414563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1426091992488817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0281043232233595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.730121762474848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2554618301089893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5624143444765979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4461379235911275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1627151871845944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0780324318153716, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16721737632169525, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.008109768604508572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6623070255893562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.954952189988728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061544474151726036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9012705310736138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7521916272724334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5659899278569405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2772455715229194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2482862686244887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1581536056862816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.650949387092546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4461379235911275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0817697883240935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7796059564013111, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33642606153918525, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2777406603029606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114500837836034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8118074623318705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.10358745576851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.654733480319705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.634626523866936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1974375929604163, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7580669902454111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4259813022884154, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.997654435204451, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9720388650128738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2554618301089893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5624143444765979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5573006310370836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1998500975121282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16856161425240157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.008109768604508572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6623070255893562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2767422837758754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12721216390775747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4087971952915668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6646035338228575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2443229736067856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11727580765401746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31698348104447116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.730121762474848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7483959184613351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4461379235911275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7576796380098776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.626223849732937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5228315822758437, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.008109768604508572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5102394047843188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2767422837758754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8428003457822746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6331467511387094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4087971952915668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.634626523866936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5659899278569405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5883657200158352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2482862686244887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9720388650128738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2554618301089893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5624143444765979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5573006310370836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1998500975121282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38657160357429565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5228315822758437, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2777406603029606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114500837836034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6065385005698642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3784608590240457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5599081246297994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.654733480319705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.634626523866936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1435350293725316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5883657200158352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.997654435204451, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9720388650128738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7341464435533612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20751938019622446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.340635391441839, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7659156778596143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38657160357429565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7518323223485102, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2630253277325616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7533395430136627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.568654389238244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1546106644384744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0123672118210316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6456510740850351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9198505975909073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3431391186881614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7890448722289194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.626223849732937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5837962183932272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2011347303101216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20116478932397763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1463535771435946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7775021455663564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1906100345218942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4305324950219296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0123672118210316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1581536056862816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.565897552613968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7483959184613351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5083625197177457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7890448722289194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.626223849732937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31467966685546356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6623070255893562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2767422837758754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8838985065124468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.061544474151726036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6331467511387094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4087971952915668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0374063895615986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.921760521322236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2528599000899365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11727580765401746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2482862686244887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.730121762474848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2554618301089893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6074017826450206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4461379235911275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.245080209946327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.891792317388266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5228315822758437, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.008109768604508572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114500837836034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2767422837758754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8118074623318705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.297662779013236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4087971952915668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9733571802373504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5659899278569405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11727580765401746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5883657200158352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.997654435204451, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.730121762474848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2554618301089893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.650949387092546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.573641736065467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1998500975121282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38657160357429565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5228315822758437, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5115528787251091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114500837836034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.734314692134019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3242222157080998, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5599081246297994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.131682979567502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1546106644384744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0123672118210316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5883657200158352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9720388650128738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2554618301089893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7483959184613351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.631055078023953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7733484010791343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1192204051657297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2777406603029606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114500837836034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30854749500644807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8838985065124468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6331467511387094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1588945422011796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.634626523866936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5659899278569405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11727580765401746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2482862686244887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5492513753880734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5510627398428498, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9330439782858486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5573006310370836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.245080209946327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5513444939939798, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2777406603029606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6114500837836034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8118074623318705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5599081246297994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4087971952915668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7198200388026726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6646035338228575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5659899278569405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11727580765401746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5883657200158352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.688269478882515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9720388650128738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4492021918347486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.650949387092546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4461379235911275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1998500975121282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2860099539861123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.09532072352037, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06436459662313081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18708269647416695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6217683324713545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.285402056872989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8508031204162652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286974469652231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6222995002344536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6008273083209064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7945660143227997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7402360464663675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23200429115614368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46823838602973256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7614798484421348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0213124751605656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37275446268590295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04995954991300339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5472615015621498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06897295505445755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6546755143561072, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06436459662313081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18708269647416695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3290682465732846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0556864725562176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8508031204162652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286974469652231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6222995002344536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6008273083209064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1641752616895696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7945660143227997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8297977987815635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23200429115614368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46823838602973256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7614798484421348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6786069786620934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37275446268590295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04995954991300339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.193897704185097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5453903878693864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6546755143561072, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06436459662313081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3342448801191085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6217683324713545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.285402056872989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.790387429416203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286974469652231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6222995002344536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6008273083209064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6450270578732862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2859643449265685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23200429115614368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46823838602973256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.703801568936779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3182545123886307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.145084327943585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04995954991300339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5484195310220683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2709829764943649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2417912514363774, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03873230874276208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18708269647416695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3290682465732846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0556864725562176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8508031204162652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286974469652231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0867505168004212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6008273083209064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3451938091676425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8526761472811674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8467303742573655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2843864556333313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46823838602973256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2074830038435946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.604741228061877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.552479126982515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04995954991300339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5472615015621498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06897295505445755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3004598159176613, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06436459662313081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8246397702581832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.729688214511315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.285402056872989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9673511612797796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16271773131294776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7743733225969907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0887869140670285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6875325675250892, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10212393969762151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23200429115614368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46823838602973256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.703801568936779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0213124751605656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7442287773803014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04995954991300339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8011526268368353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6628093455547428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.128023530277746, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23222180706069173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18708269647416695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6217683324713545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.285402056872989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9673511612797796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1506348042464243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0867505168004212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0206786869738766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6875325675250892, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5242085831303748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23200429115614368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46823838602973256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.703801568936779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0213124751605656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7859526484941919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04995954991300339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5472615015621498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -8.98371589493352e-05, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6546755143561072, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5543453210558896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18708269647416695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6217683324713545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.285402056872989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.597172229134125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286974469652231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6416566439815765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.594657717101157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7945660143227997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7402360464663675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23381233462224163, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46823838602973256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7614798484421348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6255183144882965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37275446268590295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6059992320913508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5472615015621498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48349402442321837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6546755143561072, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06436459662313081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2153885714222054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.284929843794871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0556864725562176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5095294689422154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2381364316987207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6322864384871933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6008273083209064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811891177768716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4100944830598905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8297977987815635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23200429115614368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1602906400576884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6863133778240741, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.604741228061877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37275446268590295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9511551085557515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5472615015621498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06897295505445755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9760661947019342, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06436459662313081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18708269647416695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3290682465732846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1083911904440313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6867255247800275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286974469652231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5868707613425957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6008273083209064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2880510261029994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7945660143227997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1079364372447501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23200429115614368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46823838602973256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7614798484421348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0213124751605656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37275446268590295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3089639131750769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5472615015621498, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06897295505445755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6546755143561072, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2832544238860857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.422828607525198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.396871151806723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6730306486498956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25852930574471955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093919017485729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2638881377490803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.473806273479858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20543048023375166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0045063721251746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.900279264430656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8158867058657988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9123822962731694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4481988120954812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5465371399808842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.43907572743216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6016641816724935, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0063894689053869205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.422828607525198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0427981575392686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.396871151806723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003661683855486597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7343916655178542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6047763136443614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2638881377490803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9339111846126036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6841725784278694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0045063721251746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.300035178212652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8158867058657988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9123822962731694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4481988120954812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0129260088458056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8076364761028183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.70456479998862, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2832544238860857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.422828607525198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.396871151806723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6730306486498956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25852930574471955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093919017485729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2638881377490803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3789705453886016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.473806273479858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20543048023375166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0045063721251746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.074993706593259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5462641032987594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.412290461426325, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.038226591332463034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5465371399808842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.43907572743216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.692235154919309, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03569614984647557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2768570902186585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.611598761136376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6730306486498956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7343916655178542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6047763136443614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6093340842898616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.4318828691569068, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6841725784278694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39150218960138083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2366959566745352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1447453427358885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9123822962731694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7491629251282795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6188629524326866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4526780616834754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.676860257036925, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2832544238860857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5234715049458867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.120170340617904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.611598761136376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.049027266773660316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25852930574471955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093919017485729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5652052137835757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.473806273479858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390449167500053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010081477485130774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8387392818512653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7722078595054314, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9123822962731694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23931812584700804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49876849017937264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.43907572743216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.70456479998862, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6153373842575465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2768570902186585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.611598761136376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003661683855486597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7343916655178542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1565448390226594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6093340842898616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6953323958048483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9339111846126036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6841725784278694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010081477485130774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.300035178212652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8158867058657988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9123822962731694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23931812584700804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49876849017937264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.683581947876288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.70456479998862, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03569614984647557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2768570902186585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7028850328643277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003661683855486597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06993866493501666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6047763136443614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6093340842898616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5598942622714893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9339111846126036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6841725784278694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010081477485130774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.300035178212652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5612910339159585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.567348166542502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23931812584700804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49876849017937264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4526780616834754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.70456479998862, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3132508874903293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.422828607525198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7936676248961685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.124682353640966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25852930574471955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093919017485729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2638881377490803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.473806273479858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09614016590750496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.80073893611742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.900279264430656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8158867058657988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.046327751885809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4481988120954812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5465371399808842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.43907572743216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6016641816724935, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02849707992867971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2768570902186585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.396871151806723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003661683855486597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.027233777507675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6047763136443614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2638881377490803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9339111846126036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6841725784278694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28682953795070015, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.900279264430656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.124606792401242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8753574228854788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19749137366564212, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5465371399808842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9846323312147625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6016641816724935, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.021292682985003974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05780675597183954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2768570902186585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16050848402202617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6730306486498956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.006994291401176578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0823244832683352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6093340842898616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8272359154468898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20543048023375166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010081477485130774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.900279264430656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8158867058657988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9123822962731694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15326828610262905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49876849017937264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4526780616834754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.70456479998862, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4269158726258877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2832544238860857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.422828607525198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.58866580796463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6730306486498956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16564216792088587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0823244832683352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0013446958422163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3179156115929147, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5259843791833738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0045063721251746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.900279264430656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8158867058657988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7971117787478224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4481988120954812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5465371399808842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.43907572743216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6016641816724935, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03569614984647557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2768570902186585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.396871151806723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6730306486498956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7343916655178542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093919017485729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6093340842898616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.473806273479858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20543048023375166, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010081477485130774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5484932122843982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8158867058657988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9123822962731694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23931812584700804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5465371399808842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4526780616834754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5245548242455023, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32003539869453146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8801497916860044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.663894618146307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3309420220011385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5291125073113371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4323850664320794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7886737802912134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7728002145911816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.018069667730469252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22123212717367036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8493200163349173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.004591583303842128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8251630215464127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.261627665455598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1053590931588566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8879382374826703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5175235654879993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3744435683662988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7703969918783948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.463563335420855, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32003539869453146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8801497916860044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.663894618146307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3309420220011385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4949113283244468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3487379465516858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7886737802912134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4496088883153018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5555186377569636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43052623151547015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8493200163349173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3131458578581727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8901515241294518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.261627665455598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1053590931588566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8879382374826703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5012166926384247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3744435683662988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.548795173781919, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9464480864006743, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32003539869453146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0558417054331517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.663894618146307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7191858585120392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5713606515819427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4323850664320794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4040642331518932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7728002145911816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.018069667730469252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36513842049104706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17041976140496695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.004591583303842128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8251630215464127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.261627665455598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1818407117423684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9174306007869516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.555591566238524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3744435683662988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7703969918783948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5056929975938194, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32003539869453146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8801497916860044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.663894618146307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4723474291328422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5291125073113371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4323850664320794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7886737802912134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1086087761554397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20358422645455174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22123212717367036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8493200163349173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.004591583303842128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8251630215464127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.261627665455598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1053590931588566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8879382374826703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5175235654879993, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.796607175436253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4663842380669425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.463563335420855, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24709731816011882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8801497916860044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.663894618146307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4280498719085353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.118366373078866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3899360735109101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7886737802912134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7728002145911816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.018069667730469252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22123212717367036, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8493200163349173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6270909983468471, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.051422164297253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.261627665455598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.320196513983093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8879382374826703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.500246538459915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2968130061886907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7703969918783948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4680870680127436, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32003539869453146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8801497916860044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40092368847168197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3309420220011385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5291125073113371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4323850664320794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7886737802912134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.316534410807775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46417743538795747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14385963213571812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8493200163349173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0077856277473913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.051422164297253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.261627665455598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9847471583242422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8879382374826703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2848982204696773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2968130061886907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5653601146811251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.463563335420855, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1354687748522485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9887097704255273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8165148702097751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.764085962745396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7097098960416064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.230446207125917, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7603618983144301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1354687748522485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768196367307763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05658609931663228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3427609925774946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5734853219456634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.208226543745824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3050192829559983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2712778458910605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.133356771976683, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1354687748522485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8165148702097751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2477941763426896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6285074984540233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37950192736178945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7097098960416064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.230446207125917, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04088478598850599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8138061917389962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.482284800774048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37569182372576015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8661647614930158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2477941763426896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.435815155474984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1513367440800186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3138616093563056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6339656577892687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3579586095840204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.165742436310617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0220786560989477, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30181329754953423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.482284800774048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768196367307763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2477941763426896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.435815155474984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2676132433120892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.534011609303546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3138616093563056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13172480732998437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6855557835127586, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1354687748522485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5205451325949809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3107536942982778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7165162936957852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.764085962745396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.76857128503023, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5631575164352145, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2928561937583733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.083098571761838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29592200373226585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8165148702097751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4239987407737638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8022073510970005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.400876009473923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8552282215242135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21162387017265782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5337122551405638, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1354687748522485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9887097704255273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8165148702097751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5289621946668468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4554096085289351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8053562774253733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3141287695269512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0964606004393755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7097098960416064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.382563550995173, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.564758927006766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24895677824242088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.768196367307763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2477941763426896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.435815155474984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6464890934069536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8129735186379562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7097098960416064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5717817273121222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.230446207125917, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.482284800774048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2483145852797981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6323492399882803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6904911190821785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.435815155474984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.346407192436916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.534011609303546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3138616093563056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7097098960416064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.746029569962942, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18413387023382077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1354687748522485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8165148702097751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2477941763426896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.263280197688907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29395790953271184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9143878214337215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9238400605515232, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 5.016943289171814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.230446207125917, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27477346682963144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.812600920075423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9887097704255273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8165148702097751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.435815155474984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2521562409059878, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.534011609303546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3138616093563056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7097098960416064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.230446207125917, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.482284800774048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.022493168808222275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2477941763426896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.435815155474984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35532202493978327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.39715263874456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9481716788510516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7097098960416064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.230446207125917, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1354687748522485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7293703117030814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9887097704255273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3170946408572926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6589340565179282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1166956167194888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5814008813723965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.628336804734901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.764085962745396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.797817910346461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4012450860442709, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.071963453560739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.230446207125917, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35253714850004064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6655259978478465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.365856829904388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.294351540015364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0770810146905539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8906424445698209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.857690847943003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5906761486677862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0284794119160874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0727714595509057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6216620380649247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8195179799940001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3724879658082352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0526261399284413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7824461239011513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02317888650128619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.960054039240507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5868804838605362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.591709585505821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1955355775840304, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35253714850004064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6655259978478465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8346064008177089, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.294351540015364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0770810146905539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.60754893735611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.469101069199438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5906761486677862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4502042998618614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896904668034061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6216620380649247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8195179799940001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3724879658082352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4531416430188862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9647278708502336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37730003782541727, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4340977919325497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5868804838605362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.591709585505821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1955355775840304, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35253714850004064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12286556924339391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3365962022421325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8637369592335173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2875215562585989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8906424445698209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.342480639263167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5906761486677862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1348659560158048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.267653413257614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28729745754621333, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8939644182094355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3724879658082352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.444166880610974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.96063041472925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1348084407192238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.960054039240507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0177790313951436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.591709585505821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1955355775840304, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.139534033278118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14768226645825588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.365856829904388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.007430166660295889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38913416458314587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.127809991065913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.689294471309766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42467117973776947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1348659560158048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.879599175709252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6216620380649247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8195179799940001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34107473111148773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0526261399284413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23652336591220857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22567084293231246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9396329026065956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8962313660086967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.591709585505821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1955355775840304, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9674889919992522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12286556924339391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.365856829904388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18655176032379106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2875215562585989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8906424445698209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.169142395340771, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42467117973776947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6152871395131378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0727714595509057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6216620380649247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8195179799940001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3724879658082352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.444166880610974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.96063041472925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02317888650128619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2850674970224767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0177790313951436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9763241749275706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1955355775840304, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.930539855820059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6655259978478465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.365856829904388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.294351540015364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0770810146905539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8906424445698209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.857690847943003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37361695016938573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0284794119160874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0727714595509057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6216620380649247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8195179799940001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3724879658082352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8340085881760277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7824461239011513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02317888650128619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.960054039240507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5127557333199824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.591709585505821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1955355775840304, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1968648450536348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6655259978478465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4003640796137051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18655176032379106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12116220966200353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8906424445698209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.857690847943003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0075465779973441505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4542058864526304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.267653413257614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6216620380649247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2556921724607877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3724879658082352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4042299826714484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.96063041472925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02317888650128619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.960054039240507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5868804838605362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.216098558247091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4813286104869898, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.636851276885043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0559421398411792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7255233826045231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24893473522824797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.45731938196342, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.857969378471532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9712581411591588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8712931833089317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.022566649961693552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.11963901267415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.239432075401836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3234609769780716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6759579159765883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2260388768176054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7171769464522244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4368547428734474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15201066195117763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8339010762697249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -5.4372164415837165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5351144509514678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7908374212797615, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7608458654997983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4353379008894708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7880554633820256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.722164076162191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0916332220092477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.520657671294344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41862228275875396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.676682716991043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4884109821286124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8538884787989253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9573869299412485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8498551889954151, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6406394920402291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8768104121957205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.36065441148995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16306891118089184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9013549025783867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17935095054824346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4676347281773219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8369910934164688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8815467475692994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4525126372425776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7823024612706562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.453976426947243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4755554755866327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7599497960495706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.531255290460855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12939017738345782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4242345994828347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24787341801561985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7551067502726023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2944145265525373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.818361643597741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16360609226762127, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6129570603771763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3476567791288926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.6724106334207907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3131093906329112, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2765027280066288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38030651799418635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1682657253208004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9593594138488215, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.521346281868349, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24222105182220766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3133757063158704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.716563798590623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8373997908662592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6583327116350155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.185307034204204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.089456240556657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8041780691295055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9587941335528889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9690084391182956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.183934180600264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17301412121203574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7332254650528243, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.711549680418923, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13770790597937677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8319282502074243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2800283694868737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8163334067758619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6281251402778265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2578739448397019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4281688121426583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02387747531096554, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.522206968467175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1021850916710427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1790077901033582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32570313559207476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5110799125370229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05208218628659764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6907851861117775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0122845741135547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6322540208435665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7572906574058593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04875456349396312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4875709554174924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15361661101033733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0847548701745895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.959637378261806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2626799199307905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38320714303757436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9633683092559828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1468183671229446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1060755358579416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0596327812447726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.053909640887081875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.401338282302895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.702950708890107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.512367075062636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3518484475575492, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9780239589869786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9432241054907057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09337793103796352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8831909283593395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.238023939673842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8925910741837129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2288773284990298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6003394023909967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.394818298916084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6434876173586607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4934592864100322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5891174333089453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.414901693097873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6405205324510717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.751816752278969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04039621418119447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4688859732538755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.246121591411398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9146568824960573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7322067558370786, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9780239589869786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9432241054907057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09337793103796352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1693237298677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8984568544933997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8925910741837129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2288773284990298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5768787849821146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.394818298916084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6434876173586607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4934592864100322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0323949324843034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5435031309683105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8081266645826892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.751816752278969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04039621418119447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.084824824010699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.246121591411398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7411398123512551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7626516778217685, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9780239589869786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9432241054907057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09337793103796352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2682292353424671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5082839196332083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6039067809920908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.736007528733607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5768787849821146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.394818298916084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7006109716653175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4934592864100322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5891174333089453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.785335529828397, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6405205324510717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.751816752278969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04039621418119447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4688859732538755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.246121591411398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7411398123512551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.856977013001859, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9780239589869786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9432241054907057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09337793103796352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8831909283593395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.238023939673842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.808500082484077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2288773284990298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5768787849821146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1987223287120936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6434876173586607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4934592864100322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37616906181448406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5435031309683105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6405205324510717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.751816752278969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04039621418119447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4688859732538755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.246121591411398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5270916023086256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8546830045122817, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2085952349414375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2100438577650408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09337793103796352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8831909283593395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.238023939673842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2167852186164998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4844861156762725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5768787849821146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.394818298916084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6434876173586607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7975229791559864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7868600285453384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5435031309683105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6405205324510717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7853328481550883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04039621418119447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4688859732538755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.246121591411398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7617824114132214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0494809032952856, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9780239589869786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7142965950220321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1864816580563885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.059202660842769, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.238023939673842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1236654372738273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2288773284990298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5768787849821146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.394818298916084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21509576151500553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4934592864100322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5891174333089453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5435031309683105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6420101528349291, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9220215300310655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17134336424478477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.938656908817492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.246121591411398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1332511062889328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8546830045122817, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.034898245666154404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9432241054907057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09337793103796352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8831909283593395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.238023939673842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3518304963330063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2288773284990298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5768787849821146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.394818298916084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6434876173586607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4934592864100322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5891174333089453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6003267415485762, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6405205324510717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.666019814006718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04039621418119447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.736258067398079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1165768863714154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1762744529242313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0517776086082695, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4057712378037717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3386717021191932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1634011298085436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.868147579261027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.238023939673842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8925910741837129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2288773284990298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16238379902428457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.138271439430474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06440785578576425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.624687837996296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6199921265519035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5435031309683105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6405205324510717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.751816752278969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04039621418119447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.384640660542571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.246121591411398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7411398123512551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8546830045122817, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9780239589869786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9432241054907057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01791922884313113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8831909283593395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4085507883027035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8925910741837129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.05454671106401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5768787849821146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.394818298916084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6434876173586607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20697262704680042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5891174333089453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5435031309683105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6405205324510717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.751816752278969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04039621418119447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4688859732538755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.246121591411398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6333669931407091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6072292481318249, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005929719888613266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7533395430136627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7120479191622302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.174103988970625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0547118922997234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1546106644384744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3966130340108114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1581536056862816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4209502445610815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5573006310370836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.073060244751074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.314195949470352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018104869170633652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2901457231953659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.252097855453411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6848722934128793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7120479191622302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5420938471448138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0547118922997234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1546106644384744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.780134591583937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1480969922484625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9676917644368683, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1581536056862816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4209502445610815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43640073291289294, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.073060244751074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4208450585822017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 12, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.284471472305197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.223801730136313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.140683608504206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.084799061246106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4008134473787255, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.8237844944737591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1546106644384744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.930693684909201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6351736547831697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7552789918760177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1581536056862816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0865623568521388, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6701784401223754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0842661766703374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.314195949470352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6396382295233396, enabled: true}
      - {innovation: 26, source: 1, target: 12, weight: 1, enabled: true}
      - {innovation: 27, source: 12, target: 6, weight: -3.4008134473787255, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005929719888613266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7533395430136627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2489191583778565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7120479191622302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1410746392415816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.174103988970625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0547118922997234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.839594405950111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3966130340108114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.38952008316738473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48636341680555273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.917339037890945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.15587899206556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5573006310370836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.073060244751074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.314195949470352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.284471472305197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5126905583446325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9861058582502804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6368788730603434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.849260322368982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.174103988970625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2900510758323689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8207751066421762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.975804300393254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.674807139381862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.839201739972376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.187863685201315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20885584783665379, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.456665782784016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2507425932314638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6523828529691014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6396382295233396, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.284471472305197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7210967564901646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7989692068115912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.40424069735897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4694019774533438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8207751066421762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.930693684909201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17898674161856742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.259772940545534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4052762129956029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.456665782784016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2507425932314638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6523828529691014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6396382295233396, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3096014059951564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7210967564901646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6553260644442855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.174103988970625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3104243024277058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8207751066421762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.930693684909201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6851369464393235, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4052762129956029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.456665782784016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2507425932314638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6523828529691014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2724900950319302, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08074000704149042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3104854330375488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.084799061246106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5811958668544266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3104243024277058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8207751066421762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2497508334672984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.975805108941163, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4052762129956029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5458029701348692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2507425932314638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6523828529691014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6396382295233396, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.284471472305197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7210967564901646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4493173211758046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.084799061246106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.523308783170916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.174103988970625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3104243024277058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.061017368042376674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.930693684909201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4052762129956029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.714738150981809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0598858294615658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6523828529691014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6396382295233396, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8922967530517144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4278368843534306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.420887393051569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.43664243819115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1016523337008683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3104243024277058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8207751066421762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9462104779788834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.330460619979864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.757407944188345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1377594591762658, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4340731506274416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.1342619994563705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2507425932314638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5923064739183728, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6396382295233396, enabled: true}
  - id: 10099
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005929719888613266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7533395430136627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7120479191622302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.248572608882136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1198603515954435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.613663831300248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.094214244358472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.930693684909201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8397930470556842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.208477824092041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0496495443622473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023210630180840797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.787705337658113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2740480197027435, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5573006310370836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.073060244751074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6523828529691014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6396382295233396, enabled: true}
species:
  - id: 25
    best_fitness: 2.337971523912418
    last_improved: 30
    created: 21
    members: [10000, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10010, 10011, 10013, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.005929719888613266, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7533395430136627, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5647904895954399, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7120479191622302, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6349348486281142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.174103988970625, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0547118922997234, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.1546106644384744, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.930693684909201, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.015046330352232629, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5736723154085663, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8022234790163627, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1581536056862816, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2679768866397234, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.08287716552780758, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.364826558515685, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7890448722289194, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.314195949470352, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.05599918688244493, enabled: true}
  - id: 127
    best_fitness: 1.6898265817498626
    last_improved: 88
    created: 87
    members: [10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.06436459662313081, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.18708269647416695, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6217683324713545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6662012729876813, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8508031204162652, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8286974469652231, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7741861317001495, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.6008273083209064, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.16996827088104632, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7945660143227997, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7402360464663675, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7493722332101818, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.17645644868061938, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.21483112544106753, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0213124751605656, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.37275446268590295, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.04995954991300339, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5472615015621498, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06897295505445755, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6546755143561072, enabled: true}
  - id: 128
    best_fitness: 1.6898265817498626
    last_improved: 88
    created: 87
    members: [10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034]
    representative:
      id: 9947
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7292452951026387, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.37358669822505186, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.7134128482581157, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7947000253467604, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.396871151806723, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6730306486498956, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25852930574471955, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.35143041288115384, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2638881377490803, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7545889705809661, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.473806273479858, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.32876526687359364, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0193878388534279, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8872325956850105, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6798742116005116, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.9123822962731694, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4481988120954812, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4936225313264373, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.43907572743216, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.9887232248218027, enabled: true}
  - id: 133
    best_fitness: 1.6898265817498626
    last_improved: 90
    created: 89
    members: [10035, 10036, 10037, 10038, 10039, 10040]
    representative:
      id: 9958
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.32003539869453146, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0558417054331517, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.663894618146307, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4280498719085353, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5713606515819427, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4323850664320794, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3999559340264809, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7728002145911816, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.018069667730469252, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.36513842049104706, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8493200163349173, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5199611942960238, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6455020378104532, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.261627665455598, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.2566024303922956, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.498396017007617, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.449170021834045, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2968130061886907, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7703969918783948, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.463563335420855, enabled: true}
  - id: 134
    best_fitness: 1.6898265817498626
    last_improved: 91
    created: 90
    members: [10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.05746464076676039, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.30415104281835714, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.482284800774048, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.03944657737494664, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3257684791233602, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.768196367307763, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2477941763426896, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.578342035207239, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.435815155474984, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6952356646444566, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.16113242368376565, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.534011609303546, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3138616093563056, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.7097098960416064, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.12339940503991631, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.230446207125917, enabled: true}
  - id: 142
    best_fitness: 0.9370401912132105
    last_improved: 96
    created: 95
    members: [10055, 10056, 10057, 10058, 10059, 10060, 10061]
    representative:
      id: 9995
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4251802449420268, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3925540638370113, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7149175880432568, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6216742898240336, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2875215562585989, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8906424445698209, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -5.1497863486567335, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.42467117973776947, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0284794119160874, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.0727714595509057, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6216620380649247, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4554320409505724, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.250584171627847, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8388240876128983, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.7824461239011513, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.02317888650128619, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.32452808898023555, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8962313660086967, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.591709585505821, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0061245120572868, enabled: true}
  - id: 145
    best_fitness: 1.6898265817498626
    last_improved: 96
    created: 96
    members: [10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9973
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.06040470040932161, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6346313197222606, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.8257132540541896, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.370302313019703, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6512590897533583, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.34899066369100346, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9338779940710149, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8979731870038745, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1155336300023933, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3889966308528627, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0260746580238718, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1425651113597348, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.328236632994123, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.604476061284789, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.135473176681823, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.360680112223216, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.2021630658076283, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.163900309028497, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.387264150257581, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1575470179493932, enabled: true}
  - id: 146
    best_fitness: 0.5093450585256338
    last_improved: 99
    created: 97
    members: [10012, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088]
    representative:
      id: 9984
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2777406603029606, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9432241054907057, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20157644335438235, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.272969962900953, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.8263512464643905, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8925910741837129, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2288773284990298, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.362305732755403, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.952118285411785, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5701896846863876, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.7072240835726262, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5891174333089453, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7554385303505566, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9818032876428158, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.2792633733427308, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9197147430939854, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.718065796789393, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4684306542677186, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8886340064801761, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.11904566775176029, enabled: true}
  - id: 151
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10001, 10009]
    representative:
      id: 10001
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2777406603029606, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6114500837836034, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9902234627967075, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2294654928773525, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7164861017520028, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.5599081246297994, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.654733480319705, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0374063895615986, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.634626523866936, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5659899278569405, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.48749445777414563, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1426091992488817, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.0281043232233595, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.730121762474848, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2554618301089893, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5624143444765979, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4461379235911275, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1627151871845944, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0780324318153716, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.16721737632169525, enabled: true}
champion:
  fitness: 2.337971523912418
  generation: 30
  genome:
    id: 3048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6160217888798742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.43722157620471, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.899305594945227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5403048451018804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.694214299719399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5874177800516416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45035044096361854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0010447169273941626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761415009143705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0197626572093323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1546430888177208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4840050413562895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.001952930211263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9925700469187921, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.40067832982745405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13083504918151123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08542401869560468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4789763045460167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.350129106373331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3545070269811953, enabled: true}
history:
  - [0, 0.6969784540019619, 0.03441107515544667, 0.1378995375728807, 0, 92, 2, 6, 20, 0]
  - [1, 1.6898265817498626, 0.0881599755502776, 0.25608265708445027, 0, 129, 5, 6, 20, 0]
  - [2, 1.6898265817498626, 0.220350481523068, 0.3563122083499681, 0, 200, 3, 6, 20, 0]
  - [3, 1.6898265817498626, 0.260779774058403, 0.3578013448811589, 0, 300, 4, 6, 20, 0]
  - [4, 1.6898265817498626, 0.5566465476929978, 0.5319651723789248, 0, 400, 5, 6, 20, 0]
  - [5, 1.6898265817498626, 0.426614232308875, 0.460620747569377, 0, 532, 5, 6, 20, 0]
  - [6, 1.6898265817498626, 0.6235295907638073, 0.5972631583631308, 0, 618, 5, 6, 20, 0]
  - [7, 1.6898265817498626, 0.6067777228221296, 0.5580298488387513, 0, 700, 5, 6, 20, 0]
  - [8, 1.6898265817498626, 0.6012780808848612, 0.5631890369225848, 0, 821, 4, 6, 20, 0]
  - [9, 1.6898265817498626, 0.5705944916668958, 0.5160769232329122, 0, 900, 6, 6, 20.01, 0.01]
  - [10, 1.6898265817498626, 0.6210876373532792, 0.53546315607761, 0, 1000, 8, 6, 20, 0]
  - [11, 1.6898265817498626, 0.5963793043116272, 0.5489797273105294, 0, 1100, 8, 6, 20, 0]
  - [12, 1.6898265817498626, 0.6678281767480909, 0.5331308729308972, 0, 1200, 9, 6, 20, 0]
  - [13, 1.6898265817498626, 0.583603760059822, 0.5116862085437476, 0, 1300, 6, 6, 20, 0]
  - [14, 1.6898265817498626, 0.7386266209136625, 0.6081183779489158, 0, 1400, 6, 6, 20, 0]
  - [15, 1.6898265817498626, 0.7200041877995109, 0.5605843316498647, 0, 1500, 6, 6, 20, 0]
  - [16, 1.6898265817498626, 0.5802633066446939, 0.552314983463484, 0, 1600, 6, 6, 20, 0]
  - [17, 1.6898265817498626, 0.6733647986650704, 0.5985646519912874, 0, 1700, 7, 6, 20, 0]
  - [18, 1.6898265817498626, 0.756818730892326, 0.6259057994283425, 0, 1800, 6, 6, 20, 0]
  - [19, 1.6898265817498626, 0.715775709771782, 0.6368270093523433, 0, 1900, 7, 6, 20, 0]
  - [20, 1.6898265817498626, 0.7361375542416572, 0.6329776239885705, 0, 2000, 5, 6, 20, 0]
  - [21, 1.6898265817498626, 0.6869191232985165, 0.6520252209412649, 0, 2100, 7, 6, 20, 0]
  - [22, 1.6898265817498626, 0.8197906677153354, 0.6496675912104853, 0, 2200, 6, 6, 20, 0]
  - [23, 1.6898265817498626, 0.678589174269681, 0.5339603454646903, 0, 2300, 7, 6, 20, 0]
  - [24, 1.6898265817498626, 0.6524164114496673, 0.5854324560995969, 0, 2400, 8, 6, 20.01, 0.01]
  - [25, 1.6898265817498626, 0.7235079442704424, 0.6057854504604538, 0, 2500, 8, 6, 20.09, 0.07]
  - [26, 1.6898265817498626, 0.7474844268189946, 0.6788209584251067, 0, 2600, 8, 6, 20.02, 0.02]
  - [27, 1.6898265817498626, 0.6244292463447687, 0.580596843303819, 0, 2700, 9, 6, 20, 0]
  - [28, 1.6898265817498626, 0.6152657000030636, 0.5877929633135134, 0, 2800, 8, 6, 20, 0]
  - [29, 1.6898265817498626, 0.7101324727928966, 0.6281023555095623, 0, 2900, 8, 6, 20, 0]
  - [30, 2.337971523912418, 0.4748390820288729, 0.520417180631376, 0, 3048, 7, 6, 20, 0]
  - [31, 2.337971523912418, 0.5629891711080333, 0.46633062287485755, 0, 3110, 5, 6, 20, 0]
  - [32, 2.337971523912418, 0.5918187468772694, 0.5319159165560925, 0, 3219, 6, 6, 20, 0]
  - [33, 2.337971523912418, 0.744262018447518, 0.6003062646441586, 0, 3312, 7, 6, 20, 0]
  - [34, 2.337971523912418, 0.5682378365482793, 0.5168589419364826, 0, 3422, 6, 6, 20, 0]
  - [35, 2.337971523912418, 0.6409559740929953, 0.5881346361444082, 0, 3500, 5, 6, 20, 0]
  - [36, 2.337971523912418, 0.6450581830357224, 0.5547939053214889, 0, 3600, 6, 6, 20.01, 0.01]
  - [37, 2.337971523912418, 0.645235090312621, 0.5377768875113131, 0, 3700, 6, 6, 20, 0]
  - [38, 2.337971523912418, 0.5038362578731937, 0.4729535548111232, 0, 3800, 6, 6, 20, 0]
  - [39, 2.337971523912418, 0.47710516670828107, 0.49985462794434254, 0, 3900, 8, 6, 20, 0]
  - [40, 1.6898265817498626, 0.5911756112623983, 0.545983789338911, 0, 4000, 7, 6, 20, 0]
  - [41, 1.6898265817498626, 0.6176155972849087, 0.47268590059125914, 0, 4110, 8, 6, 20, 0]
  - [42, 1.6898265817498626, 0.6476736593351342, 0.5535129095269397, 0, 4200, 8, 6, 20, 0]
  - [43, 1.6898265817498626, 0.7574449019894915, 0.5743661299394833, 0, 4300, 6, 6, 20, 0]
  - [44, 1.6898265817498626, 0.7872600012112636, 0.6308680902957946, 0, 4400, 8, 6, 20, 0]
  - [45, 1.6898265817498626, 0.753423709386106, 0.6152220727847411, 0, 4500, 8, 6, 20, 0]
  - [46, 1.6898265817498626, 0.7303028339559376, 0.627297731912062, 0, 4600, 8, 6, 20, 0]
  - [47, 1.6898265817498626, 0.8303889926378554, 0.6213231471821541, 0, 4704, 7, 6, 20, 0]
  - [48, 1.6898265817498626, 0.7927357798488802, 0.6409332425775148, 0, 4800, 8, 6, 20, 0]
  - [49, 1.6898265817498626, 0.8612015136675687, 0.6405777766747055, 0, 4900, 7, 6, 20, 0]
  - [50, 1.6898265817498626, 0.6794359057537182, 0.6063693599303605, 0, 5000, 7, 6, 20, 0]
  - [51, 1.6898265817498626, 0.7037149796104012, 0.6593606050015601, 0, 5100, 9, 6, 20, 0]
  - [52, 1.6898265817498626, 0.7120022545060187, 0.5904127525835215, 0, 5200, 9, 6, 20, 0]
  - [53, 1.6898265817498626, 0.6871719784958844, 0.5644340575394557, 0, 5300, 12, 6, 20, 0]
  - [54, 1.6898265817498626, 0.8074517303981834, 0.6070132573257927, 0, 5400, 12, 6, 20, 0]
  - [55, 1.6898265817498626, 0.7934853504400132, 0.5575596345366292, 0, 5500, 9, 6, 20, 0]
  - [56, 1.6898265817498626, 0.6448700488152065, 0.561238782624219, 0, 5600, 11, 6, 20, 0]
  - [57, 1.6898265817498626, 0.9425737845188723, 0.644239511788089, 0, 5700, 8, 6, 20, 0]
  - [58, 1.6898265817498626, 0.932481261358619, 0.6570912052495105, 0, 5800, 10, 6, 20, 0]
  - [59, 1.6898265817498626, 0.8058299262139147, 0.6181715099511024, 0, 5900, 12, 6, 20, 0]
  - [60, 1.6898265817498626, 0.8985564393627397, 0.6468217883398034, 0, 6000, 8, 6, 20, 0]
  - [61, 1.6898265817498626, 0.7577014038697892, 0.629783577652231, 0, 6100, 11, 6, 20, 0]
  - [62, 1.6898265817498626, 0.8648835210508582, 0.6409702924904792, 0, 6200, 10, 6, 20, 0]
  - [63, 1.6898265817498626, 0.723973204810312, 0.6026956005886811, 0, 6300, 14, 6, 20, 0]
  - [64, 1.6898265817498626, 0.9178708930336132, 0.5837806789817077, 0, 6400, 11, 6, 20, 0]
  - [65, 1.6898265817498626, 0.6885123263014994, 0.5927714917081806, 0, 6500, 13, 6, 20, 0]
  - [66, 1.6898265817498626, 0.7397367178682362, 0.5840590656285268, 0, 6600, 13, 6, 20, 0]
  - [67, 1.6898265817498626, 0.7000603130732895, 0.558761104881109, 0, 6700, 14, 6, 20, 0]
  - [68, 1.6898265817498626, 0.7576822022981399, 0.6209958630631196, 0, 6800, 13, 6, 20, 0]
  - [69, 1.6898265817498626, 0.765654164966079, 0.6170576651800957, 0, 6900, 10, 6, 20, 0]
  - [70, 1.6898265817498626, 0.9367483776733989, 0.6182444411544271, 0, 7000, 9, 6, 20, 0]
  - [71, 1.6898265817498626, 0.7665532800348184, 0.6466863542039573, 0, 7100, 8, 6, 20, 0]
  - [72, 1.6898265817498626, 0.7917143666639476, 0.6472215162014584, 0, 7200, 8, 6, 20, 0]
  - [73, 1.6898265817498626, 0.9359657488652059, 0.6131388016430238, 0, 7300, 9, 6, 20, 0]
  - [74, 1.6898265817498626, 0.7699424492397862, 0.5968526389770533, 0, 7400, 8, 6, 20, 0]
  - [75, 1.6898265817498626, 0.7339091821928103, 0.6032441858646167, 0, 7500, 8, 6, 20, 0]
  - [76, 1.6898265817498626, 0.6446291015288352, 0.5403839957616601, 0, 7600, 11, 6, 20, 0]
  - [77, 1.6898265817498626, 0.7166550691160646, 0.5822611034438485, 0, 7700, 11, 6, 20, 0]
  - [78, 1.6898265817498626, 0.7692724157181183, 0.632648032452153, 0, 7800, 12, 6, 20, 0]
  - [79, 1.6898265817498626, 0.937588562211524, 0.6153116197546181, 0, 7900, 12, 6, 20, 0]
  - [80, 1.6898265817498626, 0.6989825940859765, 0.7036330298452433, 0, 8000, 11, 6, 20, 0]
  - [81, 1.6898265817498626, 0.7582123976004246, 0.6405141731119658, 0, 8100, 9, 6, 20, 0]
  - [82, 1.6898265817498626, 0.8235277938887726, 0.6274124175118367, 0, 8200, 13, 6, 20, 0]
  - [83, 1.6898265817498626, 0.7428222178296745, 0.5852729698485117, 0, 8300, 9, 6, 20, 0]
  - [84, 1.6898265817498626, 0.7528856176626476, 0.6221356978455829, 0, 8400, 9, 6, 20.01, 0.01]
  - [85, 1.6898265817498626, 0.7571011103660894, 0.6039339122162556, 0, 8500, 6, 6, 20, 0]
  - [86, 1.6898265817498626, 0.7355831659752121, 0.5713804037335173, 0, 8600, 7, 6, 20, 0]
  - [87, 1.6898265817498626, 0.7475826158800833, 0.5658547813813952, 0, 8700, 8, 6, 20, 0]
  - [88, 1.6898265817498626, 0.6541878757071673, 0.587339241618755, 0, 8800, 10, 6, 20, 0]
  - [89, 1.6898265817498626, 0.6471045829211829, 0.6047044880080346, 0, 8900, 11, 6, 20, 0]
  - [90, 2.000024373468354, 0.6872592243043576, 0.5895920981477086, 0, 9080, 12, 6, 20, 0]
  - [91, 2.000024373468354, 0.689790715781635, 0.6346464757235887, 0, 9145, 10, 6, 20, 0]
  - [92, 1.6898265817498626, 0.7307764740338567, 0.6063301805266825, 0, 9210, 12, 6, 20, 0]
  - [93, 1.6898265817498626, 0.7841648937238165, 0.642868173441092, 0, 9300, 9, 6, 20, 0]
  - [94, 1.6898265817498626, 0.6182584992501732, 0.5932082869222249, 0, 9400, 9, 6, 20, 0]
  - [95, 1.6898265817498626, 0.7594286207375757, 0.6198992170334774, 0, 9500, 11, 6, 20, 0]
  - [96, 1.6898265817498626, 0.7148952342670681, 0.5903353618135861, 0, 9600, 12, 6, 20, 0]
  - [97, 1.6898265817498626, 0.6571775251002233, 0.6072489871772552, 0, 9700, 14, 6, 20, 0]
  - [98, 1.6898265817498626, 0.6825809442069801, 0.6033204006385052, 0, 9800, 12, 6, 20, 0]
  - [99, 1.6898265817498626, 0.6043662362429599, 0.541175604235605, 0, 9900, 10, 6, 20, 0]
# checksum f7f658425858d14d
