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

rng: 15833228262034996661 1779079131729391949 5206727518736737923 9927041585133850795 12424945706040070496 4072523131860803907 15299013602650206290 590241364784688475 3906135737558000993 18118044591714208203 9205728127544080074 14307669771650048953 5390084521575776141 14998825655057140410 14032543132683300058 7492124582822931025 2797954174704830532 15571117831694664968 12631506024537665598 13459943930185133373 8992583454658054221 9744083431977169348 10054198224652826434 4516023518796999785 18343055673451760421 672558842568011949 4773025766530834125 9754814726235913503 3343626630584382887 3111661697759723770 10545994160591848853 1257603548332296975 9939100329771518217 6083698789330263027 13239061859576391084 11368254594252638649 3502276949089209102 9114365818625253048 176991284806329325 16001641766333089700 15183713064431242026 13748616222020251452 8954969919854336408 5105390209543390917 8661040586387229411 14949742804718431818 13337906634344030796 5383732383518135021 3671032407832227703 10662608395445680339 13674431625274492638 3394870423723619775 6908395354779810806 8344045131987898015 13173746013336680574 2084398156215618673 2614326568710915087 4479050091268596156 8196974653384162916 11731039706659666957 5206355145129196910 16210964657324031981 8870480956585562419 4858459910749848843 395699444944604161 5924291274212300052 14212733916238283987 11097152481952577367 5409473830146327003 10876176041593977309 1288902303495626099 14083578277912699508 2757727429884777483 4711977532253410321 18285630552113452445 16444395161434063146 8586772851918112725 8065423957894180487 18191076642070631137 5051860547884907689 13042237709135818654 2248884575226742068 16008387974428051875 5767576517886821670 7135792822461757194 9517950670387062977 2645675756111545162 505006322744206356 13670935361691741111 12607394445850110658 9974341234083835548 9081161365365293175 8605573027042942070 126304585449688226 9808412598505007696 2181240210409199482 11393224203704005285 3381326853041410756 14953139283311771236 4924571121654834887 7032397728969595155 12856552196430688063 1617832888476093403 1469638472928595864 6346708439087363647 4957478840219187836 1307476822361652738 1777451051812645395 17957402314073073425 1278746087001871788 17125965374244833107 16518347237020110365 11040891473163327767 6467813880788701591 17277570712932304894 7386541113200867077 1878878156054911909 9790293528768010829 2195447750368308956 15875341618586109359 4664223146253739519 422984555720142766 11216604279720971927 3819220491207203327 2202715004402002738 10444319346061132989 12243052386631888271 3723095908899744369 8101997304758390995 15811477791325659796 5386455732511825051 3358929596867235652 18197580770528065697 6341331108808602921 1197751929274951989 10664465764674667419 11055508895787099113 18012204145817542108 2620663891807261406 14195591620824797031 4213940232726751177 9481014042936003932 7174167884006934030 13029117107766118617 68598197249222710 1404084647241573175 18332396249974686739 11234842215495551264 3732980000130669008 16539400217412771263 14563753661137003254 12768071817580663618 17128913471133811884 7938511948012790619 4369906190566021767 8239360426460053941 5992869548834837660 16843091398298970189 513678553965221129 6837009120201488351 2449108771026789844 10501050945779073832 2583484792123585138 9187824880250358215 3895874859252301121 12787706076645394736 6528957742602159754 16988373935214057256 15767152408481204846 2552239043329288921 15094505728793090795 8736469688046971300 588124082584950978 11828234891724850775 1218442482434964493 11211210909457128451 11761247237949578749 80298693400897054 17479871119128478859 8774532729194086336 7117733146286153789 7227715129554878175 5295579091029945940 7103168206282658381 14177120787692958991 3050362354545644132 3979359148946460285 16329087217769823324 4622491729239420153 2934325118162701799 9688312236149268398 2050027163489321807 14153130233547412488 9442809168336024355 9811039641429748084 15604250835978067141 10779096068466767936 5312981720088942222 2512514437566126359 14048540639005836604 10210984355297802280 14341638914552650031 16129870117208272479 3225569027548189566 693023056605065881 17271773158506775873 5754317788602347555 5306216696628283142 7399445888648684970 17082607667883843046 6678082429196914473 7018806243135352105 11689804145111305933 14394600904762837606 10766523864761075737 16988793891468921960 10042067645418583684 298494586870743206 2959668423402986774 14424867055201416558 279136630297830507 844879093984940664 2841807855671764431 13652081621710987868 9307215855027714917 14974856767318991388 139911082897010337 13579604262881371748 945296210884033298 6246757366193408672 15847993404514560785 977115298187692250 9183297972233671194 9905701299929226690 8933029015784001269 2897526563946806267 8685900572773030107 13501923096435474210 7491977243749926917 7964202386572279284 4416606261460126656 1382018730860057268 2596453158160823899 1585344841968914401 12468397447044184450 17876687538441379166 8157976998297193404 14806600557448390485 7592665229339994631 4303225110016341752 14135751511550422825 13400560894494841729 3999211348782334430 8332979147082633994 4817335875335201390 9567997686029567908 1264436082509607392 14319421651881408985 17676661998146730268 9105567734177223948 7000772379344089798 8478756871885508101 5264468354268884350 13860974196921423185 14325411269590875342 7688064233289138110 10796646735058187457 7945892284635832404 7531825192287821306 16095243221851620651 718094827899123537 1092650022110677361 9770799305635506541 16337989632825990445 4865303132930627254 462193824844433000 18359065494449159883 16143424115602983170 1857580678022678100 2308044128514757107 6138939250577804282 18025061279906389374 13116805419265218095 10087166763795219695 3344532612836436991 5862534824733588449 5379276896678691577 10963316896968324532 16694704612882771790 2862461937733356587 17236990097764108221 10365978850524988691 10645832005624674335 16133695254682399368 6562710939699370313 3594879438617813259 6442956582724432957 1158374745751178984 2055375147110278154 7567663210379086786 5598774699433991936 6017995275357739850 447125824765691793 1097319038498596301 15737798725474135028 7688645903825202729 10889600947023497570 4966579886743048309 570279502452497844 1761131752573633848 7938769617550197886 14955422731314964102 84
next_genome_id: 10000
next_species_id: 35
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [0, 12, 20], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 5, 9], [0, 6, 12], [1, 6, 8], [3, 5, 11], [3, 6, 7], [4, 5, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6286204217803394, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2144686391606851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7537847403364091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4306112144614014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.166613264228357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5109726553436973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7568396831105563, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9631350103266798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9643494557456254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6453933115220021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664405355105047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6259099000253905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.398117292113127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7281525154070633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.849138003706045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021267807317986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12857998357151335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7922761992797955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18242688193750578, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.509648990610456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20530747230596944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2213798731411174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0738295857520446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162063407246113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7940708405767922, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3978813015192245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3720705818633882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27911132082510415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6502420153107344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2992525312976866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16713604972682816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.754061567663552, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1818462989784684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.27453691119206, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0035881859708597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.56793166473225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09426335633585986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.641801450047078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20286532959712483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2561922339993576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.093814832853755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9907779377469732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7749248703335112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5027198958981538, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.719488931298484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.043435219301729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9779999438488048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4765984857082599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.710744225220025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.027589580246849, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.910784063034076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.031129703889308455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0247778486619805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6031929314701753, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5246342673839441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5742713517870035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7636400350752238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4346982483670337, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1567329799056907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0566582421565704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3563904449938355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.027589580246849, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8339676800324682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4212498212867813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6981188082137983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6230080822350959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41805188587108827, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7052464348745802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04706863102689696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3423811950352449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.302752959691397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0219792029022855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8324977990185876, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.653339192655924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771602068275273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5398057934611851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.399074235652038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.894883364046021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6372446323412795, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5503985769071913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8570346198204413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4063822906704543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739933946892847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2821458785707907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6312064426151165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7223324214688926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7940708405767922, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1971506499053561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7544330611264971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03166303904885415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20851198511081992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5120081283960989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.107966920161203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0566582421565704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.95635499783245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1121044743805184, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0808286815764385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35418040052415023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6153146066223134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4863949452761234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2283194679066043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7487837365906171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6310597002292975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6372446323412795, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0664911687705807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.894883364046021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7997425672011479, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7606267956697619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5074983607606484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0566582421565704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.027589580246849, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4173049268048623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8373258064627354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.56793166473225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2144686391606851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.990442126074072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5074983607606484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0566582421565704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.027589580246849, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.719776370398106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22195677767877314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6981188082137983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6301510751270845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6230080822350959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8652444840992408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35880757590358453, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4985488871307426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49931289703676685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30518143161666855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.043435219301729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4534422687231682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45300314274998144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664405355105047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4879893612022648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2992525312976866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3607574453968755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19445041304174449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6230080822350959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8606219241059117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41805188587108827, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2504923550471956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6981188082137983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9683337371605305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.875374949666128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10003897194979548, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2992525312976866, enabled: false}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.220884122837474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03260542375560804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9575896905047787, enabled: true}
      - {innovation: 18, source: 3, target: 11, weight: 1, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.2992525312976866, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17082149892664417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02801270900218278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7625799266173685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22700574634815285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2695690715336403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5935835254540183, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20373912157287477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06980186464227378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9337771312446799, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04160909337859181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6218857701122203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3720147152280856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.683967021626486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9098788289514473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27113757607881595, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9136848417553651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1632613317253529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.86596860915508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8652444840992408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4996780672972306, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.101583165149715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9136848417553651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7191592557094664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6345665138622683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1380875482819692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18652093423660232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3833130466112823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.458916492248983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.683967021626486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8790026980712509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5112596466049231, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8015683056945389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6101073962934334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.652154110803441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7940708405767922, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8292632575996248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5074983607606484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0566582421565704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3615703072010767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.027589580246849, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10435358042240861, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07740898148070219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.013496408950094851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22700574634815285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7303004400048236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1926156364521376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9827010304534922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4722044361492719, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08277715075588898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8507484522174089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7719477411114761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0254509361824158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04706863102689696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5285811934795256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4896570671390728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5984435547099952, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.2763411670289585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.045904375413325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.059989919265453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8324977990185876, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2507018925968192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3637268374068814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18725172734660872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.763016577498775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1818462989784684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.012442307477427028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6310597002292975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7052464348745802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12696067414234624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8964251521802099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16142964508900676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2049181230909585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8766248154792622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7951430715805732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664405355105047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7052464348745802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8373258064627354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3052997966593528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9898260795956649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8551713601899216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22700574634815285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664405355105047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7997425672011479, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.719776370398106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22195677767877314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46661908380154216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20373912157287477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.86596860915508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8652444840992408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1862655217966147, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011194969069923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18652093423660232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4545320167862381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45300314274998144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6979777446902682, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4055605757613828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.086710990740072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7317425664772504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6286204217803394, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3995345937073187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22700574634815285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.894883364046021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4418445686102257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5027139025524201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4173049268048623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.383521875430073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7489519945786529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.657442684084117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5112596466049231, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.955421361275231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04706863102689696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7766553162495753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3969614576223978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6658926869725006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8835622821653633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09737844692461606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8964251521802099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30518143161666855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6150686147707294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.297261416088138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21792275468108246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45300314274998144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.133092829452613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9928641126565976, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1446510570885733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23549088034473678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6230080822350959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41805188587108827, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7052464348745802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27699866350760605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48569218176774415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8851035535654355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0566582421565704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7570439356295785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46942145979618244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42332644406356823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2992525312976866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4585233622922518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.384861166934518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.84755134363205, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.639541929443819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06479141515832443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22195677767877314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.030764329592635642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6310597002292975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6372446323412795, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7175885647293556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12684596802233195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18832900906356853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7901131240636065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03422622312745327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6230080822350959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41805188587108827, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.719776370398106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7234946178686084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.052094211311823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.059989919265453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.043435219301729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0566582421565704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.027589580246849, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2662031894344412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7621531012383209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.043435219301729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.194834298692773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.896793176265781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23497038032248813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.043435219301729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8570346198204413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7021892068121467, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2144686391606851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9244728782356095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.031129703889308455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0876706932182601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2432130714214393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.256282638987966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43636797739157784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.157334112777473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6192085665254909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4106511028008557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.043435219301729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1275697621046383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07475200908970203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8324977990185876, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6866506688732072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3244633396004499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: -0.15512859568758175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0164803635747786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9222640215952995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.000421005030223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016981744339817993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.251459798161629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8373258064627354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7745087468916716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.56793166473225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7997425672011479, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.127215599776836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9234115006902381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2167942656054866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6981188082137983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3832965237269725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.86596860915508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.090096908807234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41805188587108827, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2144686391606851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31425252516210067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33351756128326193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0678411388366067, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011194969069923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.096212703887645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7879946032214498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2601638607547616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5074983607606484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0566582421565704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08991186758441572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4758930396523338, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4063822906704543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14438034679511658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20373912157287477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.059989919265453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40001425417465086, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23844056244829664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36325813367302795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2814049168379523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2122182146196285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7358981711940169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5899883873006683, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2868411345752557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15567867962178417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021267807317986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7951430715805732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.759778550673407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18577249497058884, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7419258961697057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4173049268048623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6155133291606759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.046761925351986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.650688184651817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10003897194979548, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14125661283367885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7120936292102529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.462175536681698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13092104969984103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19587775247919276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8885131282023746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8356673058196052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4463772938698993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1396900840792357, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4063822906704543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4418445686102257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3020494904816275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6198318767745914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4627371159820055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1818462989784684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7711132071064941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6372446323412795, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04706863102689696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4050592142810545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.355531905531741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09895868118016304, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.3423811950352449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.045904375413325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2350641349107017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1489990202684464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18577249497058884, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4022560452802403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739933946892847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11737034842623001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8681225573422955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646197643423676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.800469401352499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2072245941029758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1959164779452067, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49044144454264504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.675994909422317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5733909872912328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.591143561789762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0620270055970733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.567357773670781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15938631636941503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6297371264357416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5074983607606484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24788741863490193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3243159994063398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4418445686102257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6531772854013643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7507322792192185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1818462989784684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6310597002292975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17480145755946108, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1249550516880913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0744179722150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1214409809105117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5735823240030494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.159811965274599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4154691870141298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7951430715805732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.686568038006391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18577249497058884, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12696067414234624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4050592142810545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.355531905531741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5021267807317986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9834811336863767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11880390144030106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18577249497058884, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3436694640397697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46312101271567274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.295771631460858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4896570671390728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5984435547099952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.683967021626486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.045904375413325704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7996930033964786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.059989919265453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8324977990185876, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.856852138452874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2709309131509906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3020494904816275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6229182609696284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20373912157287477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8383185803077564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37448312383890525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6372446323412795, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4955744782312176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8276990086503488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22195677767877314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.252933133966863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.86596860915508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7240111151904252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.236948346681348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44399641894950076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2821458785707907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5716824375546421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24634631608797009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9839508163912977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162063407246113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6058506259433655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9570216538259783, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12696067414234624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1736556200908732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.355531905531741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11645160510171765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1459292941912953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7951430715805732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2350641349107017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7053645991229827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18577249497058884, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35934570766940366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1504345984208806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32939340028309383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9136848417553651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.683967021626486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8172896957010303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3535112702547911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2992525312976866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7332179826520083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34831954194046333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.461178281505706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9136848417553651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6763174971591441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12398816512543018, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7846279606413629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17444757841507474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6074045782897939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5682380985907496, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7125011956144487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3905575799945858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1489767270189555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7308946805010795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5619354781552732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7164742222294516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.331681483726032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10003897194979548, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7011194969069923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694192877753895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2821458785707907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 1.182521711400567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7162063407246113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1527045975415018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.492153284795533, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4135877902616252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739933946892847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.355531905531741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7223324214688926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.686568038006391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18577249497058884, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7189959102252139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739933946892847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.55573459829575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3225251480420662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0888145965470095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5906995454783095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009834311001060358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642881588408122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40001425417465086, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2836527671100708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3739933946892847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4541709319883579, enabled: false}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.003190313934132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3050417644865153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19323364402127774, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19156963584981232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.189900271345479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144529806393272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6565845412055582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8492336321831722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8664405355105047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09273586008159601, enabled: true}
species:
  - id: 0
    best_fitness: 0.7159228766831722
    last_improved: 82
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9804
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.494915993444518, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.005458818444292746, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3036914810757423, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9136848417553651, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.550885523853061, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2937710485619374, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.27644237960620055, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.372460771086598, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.48858964062249033, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.051545666199227624, enabled: true}
  - id: 34
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [9911]
    representative:
      id: 9870
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6016492464109173, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.797261886403618, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.48725090034833807, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.4443176222567, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8829535448670618, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.86596860915508, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.454344467570324, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6486403575484257, enabled: true}
champion:
  fitness: 0.7159228766831722
  generation: 82
  genome:
    id: 8237
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6286204217803394, enabled: true}
history:
  - [0, 3.591282206772639e-99, 3.5912822067726393e-101, 3.573280678843319e-100, 0, 15, 1, 6, 10, 0]
  - [1, 1.34514059165655e-80, 1.34514059165655e-82, 1.3383979898404305e-81, 0, 117, 1, 6, 10, 0]
  - [2, 1.34514059165655e-80, 1.34514059165655e-82, 1.33839798984043e-81, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043639e-16, 0, 334, 1, 6, 10, 0]
  - [4, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 400, 1, 6, 10, 0]
  - [5, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 500, 1, 6, 10, 0]
  - [6, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 600, 1, 6, 10, 0]
  - [7, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 700, 2, 6, 10, 0]
  - [8, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 800, 1, 6, 10, 0]
  - [9, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 900, 1, 6, 10, 0]
  - [10, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1000, 2, 6, 10, 0]
  - [11, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1100, 1, 6, 10, 0]
  - [12, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1200, 2, 6, 10, 0]
  - [13, 3.427467216028984e-15, 3.427467216028984e-17, 3.4102868210436395e-16, 0, 1350, 2, 6, 10, 0]
  - [14, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1400, 1, 6, 10, 0]
  - [15, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1500, 2, 6, 10.01, 0.01]
  - [16, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1600, 1, 6, 10, 0]
  - [17, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1700, 2, 6, 10, 0]
  - [18, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1800, 2, 6, 10.01, 0.01]
  - [19, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 1900, 2, 6, 10, 0]
  - [20, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2000, 3, 6, 10, 0]
  - [21, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2100, 2, 6, 10, 0]
  - [22, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2200, 3, 6, 10, 0]
  - [23, 3.427467216028984e-15, 3.4897720591559454e-17, 3.4102240865054464e-16, 0, 2300, 3, 6, 10.01, 0.01]
  - [24, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2400, 3, 6, 10, 0]
  - [25, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2500, 3, 6, 10, 0]
  - [26, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2600, 3, 6, 10, 0]
  - [27, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2700, 3, 6, 10, 0]
  - [28, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2800, 2, 6, 10, 0]
  - [29, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 2900, 3, 6, 10, 0]
  - [30, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3000, 2, 6, 10, 0]
  - [31, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3100, 2, 6, 10, 0]
  - [32, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3200, 2, 6, 10, 0]
  - [33, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3300, 2, 6, 10, 0]
  - [34, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3400, 3, 6, 10, 0]
  - [35, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3500, 3, 6, 10, 0]
  - [36, 3.427467216028984e-15, 6.854934432057969e-17, 4.798454102440571e-16, 0, 3600, 4, 6, 10, 0]
  - [37, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3700, 3, 6, 10.01, 0.01]
  - [38, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3800, 3, 6, 10, 0]
  - [39, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 3900, 3, 6, 10, 0]
  - [40, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 4000, 2, 6, 10, 0]
  - [41, 3.427467216028984e-15, 3.427467216028984e-17, 3.410286821043638e-16, 0, 4100, 2, 6, 10, 0]
  - [42, 0.00017073906702832014, 1.707390670317476e-06, 1.6988322671644928e-05, 0, 4252, 1, 6, 10, 0]
  - [43, 0.00017073906702832014, 2.0854250853632986e-06, 1.7362611963896598e-05, 0, 4300, 1, 6, 10, 0]
  - [44, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4400, 1, 6, 10, 0]
  - [45, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4500, 1, 6, 10.01, 0.01]
  - [46, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4600, 1, 6, 10, 0]
  - [47, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4700, 1, 6, 10, 0]
  - [48, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4800, 2, 6, 10, 0]
  - [49, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 4900, 2, 6, 10, 0]
  - [50, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5000, 3, 6, 10, 0]
  - [51, 0.00017073906702832014, 1.7073909632286844e-06, 1.6988322642206474e-05, 0, 5100, 1, 6, 10, 0]
  - [52, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5200, 3, 6, 10, 0]
  - [53, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5300, 2, 6, 10, 0]
  - [54, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5400, 1, 6, 10, 0]
  - [55, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5500, 2, 6, 10, 0]
  - [56, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5600, 1, 6, 10, 0]
  - [57, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5700, 2, 6, 10, 0]
  - [58, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5800, 1, 6, 10.01, 0.01]
  - [59, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 5900, 1, 6, 10.01, 0.01]
  - [60, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6000, 1, 6, 10, 0]
  - [61, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6100, 2, 6, 10, 0]
  - [62, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6200, 1, 6, 10, 0]
  - [63, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6300, 1, 6, 10, 0]
  - [64, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6400, 1, 6, 10, 0]
  - [65, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6500, 2, 6, 10, 0]
  - [66, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6600, 1, 6, 10, 0]
  - [67, 0.00017073906702832014, 1.7328056682187039e-06, 1.698765041942154e-05, 0, 6700, 1, 6, 10, 0]
  - [68, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6800, 1, 6, 10, 0]
  - [69, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 6900, 1, 6, 10, 0]
  - [70, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7000, 1, 6, 10, 0]
  - [71, 0.00017073906702832014, 1.7073910364650548e-06, 1.698832263484609e-05, 0, 7100, 1, 6, 10, 0]
  - [72, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7200, 2, 6, 10, 0]
  - [73, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7300, 1, 6, 10, 0]
  - [74, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7400, 2, 6, 10, 0]
  - [75, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7500, 1, 6, 10, 0]
  - [76, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7600, 2, 6, 10, 0]
  - [77, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7700, 3, 6, 10, 0]
  - [78, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7800, 2, 6, 10, 0]
  - [79, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 7900, 3, 6, 10, 0]
  - [80, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 8000, 3, 6, 10, 0]
  - [81, 0.00017073906702832014, 1.7073906702832014e-06, 1.6988322671648323e-05, 0, 8100, 1, 6, 10, 0]
  - [82, 0.7159228766831722, 0.007160936157502006, 0.0712332572500342, 0, 8237, 1, 6, 10, 0]
  - [83, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8300, 1, 6, 10, 0]
  - [84, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8400, 2, 6, 10, 0]
  - [85, 0.7159228766831722, 0.011872597652785746, 0.0848886429628022, 0, 8500, 1, 6, 10, 0]
  - [86, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8600, 2, 6, 10, 0]
  - [87, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8700, 1, 6, 10, 0]
  - [88, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8800, 1, 6, 10, 0]
  - [89, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 8900, 1, 6, 10, 0]
  - [90, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9000, 1, 6, 10, 0]
  - [91, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9100, 2, 6, 10, 0]
  - [92, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9200, 1, 6, 10, 0]
  - [93, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9300, 2, 6, 10, 0]
  - [94, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9400, 3, 6, 10.01, 0.01]
  - [95, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9500, 1, 6, 10.02, 0.03]
  - [96, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9600, 1, 6, 9.97, 0.03]
  - [97, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9700, 2, 6, 9.94, 0]
  - [98, 0.7159228766831722, 0.007159228766831722, 0.07123342682369913, 0, 9800, 2, 6, 9.85, 0]
# checksum fnv1a64 b8b3d3269bc23b7f
