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

rng: 13632213078290502556 1300223544264168424 1697607008548356438 14534268279211323465 4857427159194987055 6425527701450168588 12232564270837607041 13971147134413189572 15642214865618455325 8321439436086673122 17379789974049586925 9993633579739625925 12805528839389433049 7777411936498819700 17625770590605272229 13761353549551421965 13283499633563699662 2079129701270554491 9379702540711634578 8601178483708355363 11632342530839881700 2238580179961749909 14216056878536355400 6509852647300865195 10152132847505707047 3680875177255774020 503661228380414440 10803382950162743082 16159447618307546591 9486329786305226855 12238816947647900311 13984840864931982433 1835008829690539164 17013638551500468853 7457463158238796787 6637216601269968324 12967061868631937339 10800329465527142202 4597091932227051011 16740878494319918437 17094260160415250568 15324391623920631989 11844004204316682541 1909413335428480955 11218684037122872664 18158057533594930640 7809089084681332431 12726163682938067834 2096324061068315983 4139554114726029113 5502546539409911759 16621784572410327025 1776991034350933542 10269190769933434878 4996544565442843958 16506001225099040994 11161106027733884589 15700920824486359895 16525724040971352089 17660361908325667159 15333431938689248318 11474790554451261713 7457647809257316378 10544104460589598562 17838440984512317494 15649650770194392314 16599177740372398548 13372548459468671478 2445583945357641256 9480029923171031408 9298006760055042768 4435865391686261892 5202913056645343539 5251944896491838005 1167578707914043143 13642260256810224535 11601601602875337798 10547516172014346261 12407650735717323064 14718996470587649669 8275292946208799943 14359008769860978228 7221511017351264398 10848553645992821292 817962518683088678 17690768131062130499 5110888840437526264 12205854588841775261 7456261573073852681 8095355345575391941 13651870941083140613 3485246604236937941 18234835998059399711 17959105248715141066 4753745463935966556 3418412677936190954 11494317495220253457 11833881369634501108 14318280350071266848 15287432817229730961 17037263681685025322 1171583715565529870 5528371766119021867 15681224847160546912 8635506186982171845 3733399105377537946 11302928701088724742 9200648928541885218 14128903170206006291 4738332222685130706 1308053610110647563 625417554324019003 535377687441449481 15802162843669287538 17950909056160040517 14844806737966429815 8610379713785035284 10794684846683252321 16891110604170429840 12673730590543228265 16854563684159644291 6733290726669462653 5180552924909876659 13962449406071003814 9675082553971299772 5765740797935193486 13901549677283035141 5407930631950428424 4000996550925612245 8633319174156834343 2285279451102153926 13816218097291126870 17763664727498269813 7357425878858350711 9778516487204907230 759916545331486512 7681339707210612618 3622989078264390058 3862712505923281389 10763205904268801419 14324801783812790402 4097167388627945543 9108364246377789960 16882808729402940363 18026412921069678234 15970159614348784503 7669032596388737906 5788640691756996075 3019397083608677223 14648128736323881106 3250718831568794391 4096385890867481094 12269301952364901114 972082935093160070 7480108254465793243 7955944656699756206 1258160147540137961 14075262289014041327 14588271218067070367 14816477814162469620 12081849178185680048 16900176414406263761 5982728386871734058 17637551525154232818 10270288590152318517 2069490146022458690 8376247408529781268 6801822314896698506 16439851030903794350 4738185620064012790 3367014894024459840 15987659106787002662 6589511118776901912 10392567661244952621 15757385122548469246 1596589238026847047 14280255083382883148 990270895552825358 4904614812698010983 4806654836296739099 14606373330934638653 3390561565664863448 15947743220868150267 2368155876556483206 4374877537723118768 16422407625510076683 13135573277071810195 18272157060168079642 9026987446387917098 7272983112992218383 514972994632692088 502372890995264212 14191481694291321729 16522605848588211359 15806645379975973842 4363934121115339553 8771785317278113393 17956709815233102825 17206434975389648152 9455477677308782153 18318841777173176608 13291274163798604067 17388298698462907383 7295868633327276249 7597279725035652862 1207386712875207600 15229338906497555458 11302981039481148922 457487686846002835 1016086205409266126 494399504710782460 17783402003619025567 1815570297238053325 10162599419017845551 7620939054449445766 9591168888691514206 11890254672224551994 7832176037978296211 16740876885465579683 2182538806777787839 6210329058525692955 7260567160212129225 963111978724879925 284726750900968400 13215339085899540983 6817085298639566680 2659640048682153036 2855866460565642991 671070721921813868 18020092907980211051 7229699304791440908 10200851848475519702 15690637722212377286 1637559239984503302 6062705606141017504 11589872123319780161 387086072942029405 6818754562777077421 15764788075521268386 1191707418125178211 15341055486499051927 13160904705145998034 2760383381196045872 717963476171089758 10952830107439090524 17736118398571002057 7065082470255879037 4065482210120751513 12554017445188808027 2570904024762050648 16234750766434449160 2658777788154463649 8883419563722362680 18169689703958510872 15646483175278667339 9386800046333370066 111029580388403158 13038209779001593575 16997001549862110259 4261527980062408533 6613197798594561368 16248645629344474793 9930171275950274907 1889154208146717060 3627620561986371663 3671011885692407940 15625160559064778147 4087836360779763485 6459348416544192825 8292473783629026509 14729140481389068825 13129742177355824660 10254947200121251451 15987523850313273010 8762094164674505358 8639009098506205548 14569845993848295739 9949354018776573675 15579183612259440688 15821261353563479603 7338160728740006236 17161640210778059864 1434888645561360901 3403457739614020794 6101093886121664572 10981620909298870422 6235053400495196660 5096174537685219743 17097455179736090264 10459962060006217420 10603111981734230972 528095393082260709 12069392530153358650 15113295777798399237 14996195089990070983 14993831352598321353 7948488203235701692 16776664874620709936 5775873480590228351 4703024337874708473 17350752795704548169 4401659941028999779 13746475640393139816 11391037938585605822 9044571822203052104 15085596397613476108 16483263630713949213 12461354896832308451 11804027460100638526 18170855411349667951 6306292662438901502 4002859401692694368 264
next_genome_id: 10100
next_species_id: 121
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 8, 21], [10, 5, 23], [11, 8, 25]]
  splits: [[0, 8, 9], [2, 8, 11], [3, 5, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0077022273448812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6851480637559908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7588655052773655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36554013130454666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1138780068644594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3891430707836189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.815037512380237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1875238170126453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9261110843768597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5414385349450713, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9800594926435766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7988366236058027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8443164871595624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.861223070751017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8168764277098519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5679448470226156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1150351172766242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.178343607289327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4867913864571404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0705934893831606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6328782197101546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05586811477697162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.215319200294096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9889592749679694, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9800594926435766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8599230096980123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6246779763849551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08713520731469337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.178343607289327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.45686364710727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.022514211149667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8356630148455255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05586811477697162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8760552777626438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2356759961633514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07163488050430161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03303512448488913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2025479032237257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2483938342127998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.352995055852538, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1081888375610201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.77514147627884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5139142654304871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6851480637559908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7588655052773655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.231414636674093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29981389269252645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0077022273448812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26334038528520787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7588655052773655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0072584222472716, enabled: true}
  - id: 10006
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0303067472087405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16479408983879856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1743424932686506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1533180392432614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03303512448488913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6913955925177471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1590080694424893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18585876486445985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2370358502908056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2911931245162585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5139142654304871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6678249186897667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2678908425999902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6514631406426727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4259055789182533, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0915129550495664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16479408983879856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8746323074902785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.575034062937055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03303512448488913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18585876486445985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1926364355811897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25057070513738045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5139142654304871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6678249186897667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2678908425999902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.023565788521231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3052026725529182, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0915129550495664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16479408983879856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0148445260569119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8634425519544758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16598938844478212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6125677802587108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.021760432603487867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18585876486445985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2483938342127998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.636257295780646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25057070513738045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5139142654304871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.174745029649778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23365255392502887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6514631406426727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4259055789182533, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5433267807074418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8443164871595624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5814907190166454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1150351172766242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.195361263655311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1288088649005474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7588655052773655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0915129550495664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09605966386703302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22782103543066046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6384189616479155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44100740691221985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5547366989991274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9795011841056627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.198318452591853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07044888934869142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.027110794595839594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4259055789182533, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2756634796524578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018963541417965857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12091004390966464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6076823958392663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1701814963612986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4472197465809963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8531066096585886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0201383842828289, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9259841693872457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9211438840092379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7622466884104055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2306662522139473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3097422191280903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5679448470226156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1150351172766242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9941955933612832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7827201588807982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20455830676515843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1288088649005474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1891447760810605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.088349289032457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4522195077328968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16479408983879856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8972105194715958, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6384189616479155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1164189391610797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5679448470226156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1150351172766242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2734411369444611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1288088649005474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2678908425999902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6514631406426727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41773609117406896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3757973215505448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20517494390257832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17595411208980039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.806371803492904, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04767315679325131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1777438493105588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.171675709307687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8747686704325112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.648864909373885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3203530190264454, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9800594926435766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4265035703893621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8443164871595624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3097422191280903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5679448470226156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30159650348059963, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13986816355160325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.178343607289327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0537496364639027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1288088649005474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05586811477697162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3091526166842672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7505209987760212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6281382204025991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.125705297174918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7588655052773655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.015881268502623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4661229602459946, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9800594926435766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7531499012461065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11061489327460006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3097422191280903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5679448470226156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1542708718236276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6851480637559908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05586811477697162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8985893478722717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8443164871595624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.831433612304776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0103616206866373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5542947321282323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36268779609911256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0350547424800034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.125705297174918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.027110794595839594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7261733935800888, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05283738163538265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17532247789315697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7111137484855605, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3639103474928151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5230887905480324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4460339074973676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0485486044840968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0077022273448812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6851480637559908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20400313346014398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9800594926435766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16479408983879856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8443164871595624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25325655494518073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03303512448488913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5679448470226156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18585876486445985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3216617536258011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2685307378126221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1288088649005474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05586811477697162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4259055789182533, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14525346155916097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9424917039211127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7834205258069408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19497125859253361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2704362247022667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6851480637559908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.027110794595839594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5955467985739076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6591894677474748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0206192209541225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1323936117709239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.295067793256129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5136490821678468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41569827045639385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1482126956403479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6566282852302139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.331394616870409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.488485351176396, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7779783604754333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1035223758315331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6335236121804863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48087047566792196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6642869190268192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2089612124041254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6993828803142086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1005340952558442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.011263056731347948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1042284228860314, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047472536204741456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08906332910109449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.260302835921554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.901495258890176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2843082467327314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8026607857007522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2033168165574613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8000999621888605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8963353825031634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8488138583918177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7875959140530969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38424266759953074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6642869190268192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7153459394677908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1454608138034335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9753728254801743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28294802462772195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.659734037200394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699212522065543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8454923598662054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2692652750704632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7172836133540017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9050562751457463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.588321560123962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5136490821678468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07375364496981784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3510686251473274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6993828803142086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2584614042484853, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.331394616870409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34932561471949075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6066631505156613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2692652750704632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9685817777577886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06464566169098795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2843082467327314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6993828803142086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9371925606521011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0910683481328047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4796213323095606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.148251191122154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3734823050947116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0206192209541225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28735524900369586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39932982506074616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.55053914572804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6591894677474748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3595179526572809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3894634162073727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9419685382428542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0206192209541225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5456747056908633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5914710239096007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5670171975217294, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3780954221883788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23075220936702434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6642869190268192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5751019416148869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9819606067863567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16416529295366966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15095887088669463, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6003130415810283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18893533953724534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2630122429702864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9050562751457463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4253507320165204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10793209192489073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7610785318988388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5327766826642134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8228438536015577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5654799943321804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.078119423948067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0443491762934023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2285781811367019, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34932561471949075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14412714917854608, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38424266759953074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6111034360652012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9050562751457463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0293861390757468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6571720126751006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2377298975380167, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7539772969500327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -5.018194191868119, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5065731751588015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25766589912890003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.057411588020925275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.078119423948067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.48498681032960966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3054439508059985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34932561471949075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6591894677474748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38424266759953074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8325737143026981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0293861390757468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5136490821678468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2843082467327314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7794761707922877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2033168165574613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19952165546760425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3814487465105934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.659734037200394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8026794464139586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.748664989309518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30147074284149455, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6066631505156613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2692652750704632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04233491895813479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8400535088739991, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.04624280456121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6276844500298795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20567217560947637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8069116815387875, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.32538838969759176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14962044105052574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2649122765908898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.658247296288818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8049273710678301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05503904182325803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9538518271060887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3334031872954496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6061901758133699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1042284228860314, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34932561471949075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6591894677474748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2692652750704632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2547522909675495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3537507625627394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2033168165574613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5740607257586415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2824620069915047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1496253036357829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.659734037200394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13465472865024952, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9267944784727922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08842244654067644, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3780954221883788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.411804294961478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8607056621428597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5091281609887263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5661851287380245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.632134795648954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3546905078507533, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9972206807223315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1042284228860314, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3780954221883788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3426064609700574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6642869190268192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0206192209541225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1494160149715985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6486373321465104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1042284228860314, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34932561471949075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6591894677474748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38424266759953074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0293861390757468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2547522909675495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2843082467327314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5308722039171044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3209222006072636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2033168165574613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.734237228605201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1619987711553614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.659734037200394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2527942196198185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14557810084855471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3089137955706517, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6591894677474748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13555528144734846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6642869190268192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9573980588179403, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4568880935603679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6717320294879756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.45621813917185744, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7875959140530969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6531481699299462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9050562751457463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8575975448600803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0206192209541225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.7970917060066665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7053955945325086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15284901211214966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25766589912890003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5359449377819475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.066434936360661, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1042284228860314, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4326513669385594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8454923598662054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.366799030472316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9050562751457463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5966226557439192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5136490821678468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7654551957870619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9220428774871208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6994474576233973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15284901211214966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25766589912890003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9941475041654947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0683786708031877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8026794464139586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.331394616870409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2285781811367019, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3780954221883788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39533867713906123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23309997637021665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7657141719638998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4388367133691208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.663509198649045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.864706214485871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5849558324381782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3149620418604697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9097623141316221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.1166053524347275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5270798819655736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7829014268548077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0316822655479914, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8229121565381223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1309914554510074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9800368009799741, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4199005047287476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.270775598592654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8231591295326353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7224143599036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08566451883919188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04703866400780421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6564814454944006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41111836990037487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0571587608311885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4664788381425271, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7932020630227399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7690554150926372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8181153805168818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7420633302637847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08566451883919188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6308681354954353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09388510070340525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8606888419022551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4311219825489734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4411244465522657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6167564216105936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.193825236009313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2877931229996893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8231591295326353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5506106545896383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08566451883919188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0388429064099465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1711132467111813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4199005047287476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5952561021102797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9543600550480567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5221735918631185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.334437788460643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08566451883919188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2596524203338359, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3168807382083219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6564814454944006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.597990541216563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.597796532721188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0573996794920046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3442206955832835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9543600550480567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.383368604919459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8099770409583842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.334437788460643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7286251716813561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.522263921644908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2596524203338359, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1849323412287331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41698812341141644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.681252876897627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7034890746313528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2852581864344439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.193825236009313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9543600550480567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.462686681113821, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.679343531861217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0388429064099465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.483479325230836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1813478223446303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.597796532721188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8959061343364643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39555493992198965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.302876512108218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7224143599036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24051141645435048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0776499143478107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1409663478760583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38688319102583235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.37758480207823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37674932358910485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1133549614692053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8116326080915349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7267112995070242, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.270775598592654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4089674083416494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9543600550480567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8099770409583842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.582975194499856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10455441730183837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3228427444491544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9981432911380723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2596524203338359, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38275427623577674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6564814454944006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8383321255270855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.597796532721188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3925897896952035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3629605939823084, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7224143599036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08566451883919188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4188279533846158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1849323412287331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41698812341141644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1317960083185397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4199005047287476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.193825236009313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8231591295326353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04188815759099018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0917098189808847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0016756002333412762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.655204345004715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.483479325230836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8984849559927948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1466223821953505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6895320853977858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.989323804873764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4199005047287476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.270775598592654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0573788314892334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0323123278835935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9525342786507054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7224143599036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1066091469390904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5891890900967063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.135564510556381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0188933181817193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7244731255186916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4432553918664258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5902305071539069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.193825236009313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8231591295326353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0917098189808847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0016756002333412762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0388429064099465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.483479325230836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9437033326551867, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5345817515803161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6564814454944006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5331324772181114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.85399786757642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.645193821255685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.597796532721188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3172294715326878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4308199564679989, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7690554150926372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7594422049745786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7224143599036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08566451883919188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4033144504720627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1849323412287331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.223320672724103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41698812341141644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38502757368073337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.630489466976805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32638083068736656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6246145567684536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0917098189808847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08566451883919188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0388429064099465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.441122576382768, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.37758480207823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.377092380165154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7341727740154076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0573996794920046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9543600550480567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.345970916466505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.334437788460643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7286251716813561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5447785697189593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2596524203338359, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.37758480207823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7319284681056422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7518400789252694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6661365785917464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0763994365523124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6153971678479168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6340049056973152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2425540885144306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0962295037264715, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.334437788460643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49709439708550296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7496834628982852, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5173233629511296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7974461053427637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8224775951107421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41698812341141644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705111223783399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4199005047287476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8644581912894056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6670716016993274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2555005023794352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0917098189808847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0016756002333412762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0388429064099465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.483479325230836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8448891428388025, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2281536377980515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.113020902772445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1667594425476218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.007960894771162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.37758480207823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41698812341141644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6484306626136129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5484481786831692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4199005047287476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3877464959891204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8776004141079219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8231591295326353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8099770409583842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.334437788460643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.794517847753609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0321511299382484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.483479325230836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2838664474347525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7341727740154076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.270775598592654, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9543600550480567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7685210513830606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.334437788460643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10455441730183837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6080319767430893, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6911890882347997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.37758480207823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3098099057916253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9649150668354092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0573996794920046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9543600550480567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2836876792006415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.619830198496343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7286251716813561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.192957119377651, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2596524203338359, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4107356390536168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2827053480257486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.57882538168008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5015198078945566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41698812341141644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3514426407517751, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5781266554720468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.193825236009313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8231591295326353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1024396840507573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19780551130112745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.398325753228475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0016756002333412762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0388429064099465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.483479325230836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29435806316817725, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.534155096642781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6564814454944006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.054785319681261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.589552882118629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0350431679856253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.597787740693386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7684378066761743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41338615469085027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9543600550480567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1078154867377168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6297075979530975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08566451883919188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28580691382938483, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.516192838251307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6460060184096078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8193297024308144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2819084647953922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856887215465907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.489280067838589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7676763817854659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3917763463531403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.50876321611972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.574917970169443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8594824042215072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6832047941257398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.020159279330357882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9666015071033702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5359857350639641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39972106062088864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2640774643424262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.747353566079407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7614237937295384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.204087680588603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4773015490884229, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9489271057667699, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.50876321611972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9552690534035834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8594824042215072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3450728571629926, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6832047941257398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.020159279330357882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9666015071033702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9152935381651508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14774209145107114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39972106062088864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2640774643424262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.747353566079407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.204087680588603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4773015490884229, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0375298980083545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14637422072341671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20339634634102932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8594824042215072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5278438422484533, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3125078283202325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4450051489453279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4670139725255362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0988989633897808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9152935381651508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.598623276203774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5802636527818894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08583766139376814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4469773761383709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6841688522000555, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9806702008296876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.515892392955437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6170664122813994, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1662074193658682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714780437323274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10456303987905324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8151612083184567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7450656787110543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6255193790341456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.782349420323629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.249965401433593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44774332284145524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08583766139376814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11188932254058381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3917763463531403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4189761299046262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.585777376198901, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.169527940335713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4216321128438494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07997238346037427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45162233026427523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.030461928444813546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2819084647953922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1174800002430487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08583766139376814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.442401810360044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.67376446822392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4189761299046262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.574917970169443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6652598275467523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7158461220676297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7514000943108299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6460060184096078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8193297024308144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.512772634380708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856887215465907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5385328736029844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.259352755899716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.489280067838589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10289568172086616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3917763463531403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.50876321611972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.574917970169443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9245126038681337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2717095754121381, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6832047941257398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3195783766522182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9152935381651508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6998786995280953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.598623276203774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3565008648997874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3837856563896033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08583766139376814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8140203576467656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5034137225652733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4189761299046262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.574917970169443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.169527940335713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6832047941257398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.020159279330357882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14942224379577562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9152935381651508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3663605946534326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2819084647953922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.747353566079407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2183729477852807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.37522275025424334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.204087680588603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46335671123831856, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3860712297669027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7428028801183555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6830764258793949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8594824042215072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.516192838251307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3195783766522182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6493856449905373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8193297024308144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.922942666622028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2819084647953922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1174800002430487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.74030657669067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08583766139376814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39991668177785145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3917763463531403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16373878496401817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298835178512627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.169527940335713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4225929501310213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6460060184096078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7872317806441684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2819084647953922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856887215465907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5627927147281147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.489280067838589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10289568172086616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9793287076363746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.50876321611972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24312481391160445, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9245126038681337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2132200480051334, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5755820176378789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16970488984543664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6460060184096078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8193297024308144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1452937150213036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03317020255496905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856887215465907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7329038461105959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.69585955870509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5004585178809687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.442401810360044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3917763463531403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4189761299046262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.574917970169443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8594824042215072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6832047941257398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.020159279330357882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8208651661812725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9152935381651508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39972106062088864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7462812528380388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.747353566079407, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1082004667273726, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.204087680588603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4773015490884229, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9489271057667699, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.50876321611972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9552690534035834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.919666788960554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3450728571629926, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.516192838251307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6460060184096078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03378495579632734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3673027817774575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.048395505584094556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6166241968882032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2819084647953922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856887215465907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.489280067838589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3805646182232176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.717351291768286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15008894435391995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.574917970169443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41785006659099466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6832047941257398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1067140838416627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0002889689146896579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8698199970056232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0126764130641648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.102695125648087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.598623276203774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.639921668713847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7206156706866917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.489280067838589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.442401810360044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6072682406496717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.50876321611972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5997724279764303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.169527940335713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.516192838251307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6619512395880833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22491537458028077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6756950745916575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42291897142682733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37669410007441195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856887215465907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4341479544423057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.489280067838589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10289568172086616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0345909817937287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.50876321611972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.574917970169443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12055483145994517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6832047941257398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.909555550880289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9152935381651508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39972106062088864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2640774643424262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.364297509954858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6754367477347284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27101494267687476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04938758350211997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08583766139376814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06116102188253797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.477662129982035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4189761299046262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5997724279764303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.169527940335713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3474173278393553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2705670954236186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9860106619671525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5181195220878791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6145670060289186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8461322920722822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8345035486936629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.852665208243861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47714838063991105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29050829464840383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7069531356820284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9860106619671525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6145670060289186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12847336590304614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7356769527440292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8345035486936629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.261323425530629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6869975153191354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0927188047384568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47714838063991105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6166900963369467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7292311557161805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.693658879514019, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1006875596931307, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3474173278393553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2705670954236186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4517312129828058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24028365969292276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9661857203487301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8345035486936629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4009343784236845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.823086689174783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28872943320138766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3368816927519376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47714838063991105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.663794306567715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.319819766920446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3131551888067152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40621264497770526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7069531356820284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35767859689848225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.274675371307709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12847336590304614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34248748717351574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.261323425530629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4175931917832948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09093961504052939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3474173278393553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0400593583557725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4455209843878402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7168538510118169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1208237810647597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8821049085531352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.917964458597662, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4674679818853367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7845004558746435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3368816927519376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.276826381457152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34119680052861284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0400593583557725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4299279002427903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5508986073555013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3076822676174412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1208237810647597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5540321483919719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8821049085531352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.852665208243861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3575696426216357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8559698221856777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.939970724645568, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.319819766920446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7917724901076038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7069531356820284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4517312129828058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24028365969292276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12847336590304614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.046432259048068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8345035486936629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3336989180199486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2908368470626534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3368816927519376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09093961504052939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8994637984332807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29050829464840383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0400593583557725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4820813721267133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4749998682503205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24028365969292276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1208237810647597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7356769527440292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0751434895278056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8821049085531352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.852665208243861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3575696426216357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.325300054046823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09093961504052939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.319819766920446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2602483904983707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2343712031440364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9860106619671525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6145670060289186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8461322920722822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8821049085531352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1492586898484682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03742436984357167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7917724901076038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3533404521089332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642590001721107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3496061953154843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1208237810647597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7043361248701145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.852665208243861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9566665998852724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3368816927519376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1960943486393918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0400593583557725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16813602154176327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.274675371307709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3016326385007484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0751434895278056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8821049085531352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.261323425530629, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1484028488491809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3368816927519376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36467879050677676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6833526001209647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41873397796843137, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29050829464840383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7069531356820284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4517312129828058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0801908478097655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9203127252787628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27294103980760187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.249290660289307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8345035486936629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.852665208243861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45243870484774135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9988730089564598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7033972269121466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3474173278393553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2705670954236186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9860106619671525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5181195220878791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3735777315223442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11092029495467637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8779159897333142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2987952192492795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8345035486936629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.852665208243861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47714838063991105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.539915322717156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3474173278393553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7069531356820284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4517312129828058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9017784315779864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8461322920722822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0751434895278056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7030211712406986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.770470879501264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47714838063991105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6195306045695714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09093961504052939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7917724901076038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2305175889121972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4517312129828058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24028365969292276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1208237810647597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7356769527440292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8821049085531352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4427015734275803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.006786556236111574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1076668951297992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3368816927519376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7848208872537851, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7917724901076038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2104501776272847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.048250406333801676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19043283923740828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6580395448276706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3527153697287072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0751434895278056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8821049085531352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.839225197199922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.325300054046823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33381069993179424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13271215701747008, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09093961504052939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4426734067703797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
species:
  - id: 55
    best_fitness: 14.94121074567162
    last_improved: 97
    created: 46
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021]
    representative:
      id: 9900
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.10537026323038548, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5003717073171621, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8210038679837357, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.694288540735603, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0494300159175878, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6503927849843656, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1740883513208331, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.13676058017290837, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6494184827203677, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3913584735956301, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9295665726187237, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9625669092843618, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7351093062446095, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.10761178445701526, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.18248895304792834, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.0077022273448812, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6851480637559908, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7588655052773655, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.4966990012326784, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3836005380248928, enabled: true}
  - id: 58
    best_fitness: 12.36329804767093
    last_improved: 87
    created: 51
    members: [10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7139123848474387, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2437348729986837, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.38424266759953074, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.287149343303881, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.829243906240249, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0293861390757468, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.458895329129009, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5441354681670101, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5308722039171044, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1864339947174285, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0206192209541225, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.1395007926159826, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6158289777242031, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11270667817745765, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9981705745743864, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5184876535683395, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7945602804860017, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6937250238987536, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.004985385520203556, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.08934426206740897, enabled: true}
  - id: 75
    best_fitness: 9.999996480343645
    last_improved: 89
    created: 62
    members: [10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10062, 10063, 10064, 10065, 10066]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.276124845395419, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6053241699062141, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1710564876940133, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.2628976623036228, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2022082601647299, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.42140352635394596, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9173129209490041, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5041475913677879, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.07390128220423903, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5340397820230349, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.049448607060365, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7839378057464186, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7869187067479277, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.1682422097889895, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.10455441730183837, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.13060356001399, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.277351601737932, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2596524203338359, enabled: true}
  - id: 100
    best_fitness: 8.24252148643489
    last_improved: 98
    created: 78
    members: [10067, 10068, 10069, 10070, 10071, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.6832047941257398, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4220957174446732, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.796815475649431, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3195783766522182, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9152935381651508, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6405508272857413, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.03527857800759665, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2495614628179608, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.856887215465907, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3423972220229608, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.204087680588603, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9218723583528126, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3917763463531403, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.50876321611972, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9552690534035834, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.68764433017997, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3450728571629926, enabled: true}
  - id: 102
    best_fitness: 9.99524071897148
    last_improved: 97
    created: 79
    members: [10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3474173278393553, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2705670954236186, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9860106619671525, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5181195220878791, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6145670060289186, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8461322920722822, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7388516829536251, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.616722587536679, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8345035486936629, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.852665208243861, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.126680424665912, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3182019432855088, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.47714838063991105, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8124548141924184, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7697731881557176, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.4127455688950143, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8174745782379561, enabled: true}
  - id: 119
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10061]
    representative:
      id: 10061
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6705720693011092, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5173233629511296, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7974461053427637, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.8224775951107421, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.967848674848703, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.41698812341141644, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.705111223783399, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.6080272367487436, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9432678865821313, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4199005047287476, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8644581912894056, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6670716016993274, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2555005023794352, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9710671323757845, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0041225140971375, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.0917098189808847, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.0016756002333412762, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0388429064099465, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.483479325230836, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8448891428388025, enabled: true}
  - id: 120
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10072]
    representative:
      id: 10072
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4216321128438494, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5893484008887058, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4459926367489653, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.07997238346037427, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7609628551134208, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.45162233026427523, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.030461928444813546, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3680619532138849, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2819084647953922, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.1174800002430487, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.793508486740987, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8177110319445369, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.11156518304862306, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.08583766139376814, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.442401810360044, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.67376446822392, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4189761299046262, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.574917970169443, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6652598275467523, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.126072288259181, enabled: true}
champion:
  fitness: 15.693228071156218
  generation: 33
  genome:
    id: 3390
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48929210385832234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15078507665556098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7372882545347379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2894247144333675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5077208329772755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8363223837873113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.407841825539161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49884207367065675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3057029925235546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4942420217899641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8565038613078169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8597785614997477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2671517270464827, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7759159241854556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18792613727011337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4297019934488622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9670172044663823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46918620885682527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.197281196432042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.083460815789236, enabled: true}
history:
  - [0, 0.0023282891838738587, 5.952324873318035e-05, 0.00034081107979549714, 0, 41, 3, 6, 20, 0]
  - [1, 8.991464056831164, 0.21030472105623055, 1.1889096885705717, 0, 196, 6, 6, 20, 0]
  - [2, 8.991464056831164, 0.29493440142334804, 1.2893502546585078, 0, 213, 4, 6, 20, 0]
  - [3, 8.991464056831164, 0.5284113972305824, 1.4935718568001337, 0, 304, 5, 6, 20, 0]
  - [4, 9.881785204244395, 0.8189289299713514, 2.088864208530419, 0, 450, 3, 6, 20, 0]
  - [5, 9.881785204244395, 0.5717423578667645, 1.6439925996844824, 0, 521, 6, 6, 20, 0]
  - [6, 9.881785204244395, 0.6524743447716779, 1.7217621028483183, 0, 600, 4, 6, 20, 0]
  - [7, 9.881785204244395, 1.0180540406455565, 1.8708839987096264, 0, 700, 5, 6, 20, 0]
  - [8, 9.881785204244395, 0.9466800202738064, 2.2422158836944406, 0, 800, 3, 6, 20.01, 0.01]
  - [9, 9.893192025472548, 0.9266063711930754, 2.1461234989366753, 0, 938, 4, 6, 20, 0]
  - [10, 13.17564320124192, 1.1463416354806713, 2.5668876873573674, 0, 1057, 6, 6, 20, 0]
  - [11, 13.17564320124192, 1.3887279912015251, 2.831218687364531, 0, 1122, 11, 6, 20, 0]
  - [12, 13.17564320124192, 1.5470689326681912, 2.962735047282898, 0, 1218, 8, 6, 20, 0]
  - [13, 13.17564320124192, 1.7620976263477388, 3.3347230277909192, 0, 1322, 9, 6, 20, 0]
  - [14, 13.17564320124192, 1.8282020255580624, 3.3604364242068625, 0, 1415, 6, 6, 20, 0]
  - [15, 13.17564320124192, 1.5187764776409653, 3.0916405469116457, 0, 1530, 8, 6, 20, 0]
  - [16, 14.91961649477156, 1.8102404033767616, 3.1274380284307233, 0, 1698, 9, 6, 20, 0]
  - [17, 14.91961649477156, 1.8441971365067424, 3.3531758482886618, 0, 1774, 8, 6, 20, 0]
  - [18, 14.91961649477156, 2.107416301972087, 3.5712769331341563, 0, 1880, 8, 6, 20, 0]
  - [19, 14.91961649477156, 1.9289288071438841, 3.575517587469083, 0, 1966, 9, 6, 20, 0]
  - [20, 14.91961649477156, 2.1058015844976223, 3.523010465460203, 0, 2063, 8, 6, 20, 0]
  - [21, 14.91961649477156, 2.059166524985132, 3.361783553578089, 0, 2168, 9, 6, 20, 0]
  - [22, 14.91961649477156, 1.7383704026862146, 3.2533642793528825, 0, 2270, 11, 6, 20, 0]
  - [23, 14.91961649477156, 2.058286991045335, 3.6615923961326104, 0, 2361, 10, 6, 20, 0]
  - [24, 14.91961649477156, 1.7549496272383405, 3.16746910434003, 0, 2455, 9, 6, 20, 0]
  - [25, 14.91961649477156, 2.1605561364509738, 3.476563140969066, 0, 2557, 11, 6, 20, 0]
  - [26, 14.91961649477156, 1.6661285360422855, 3.119443310993036, 0, 2644, 8, 6, 20, 0]
  - [27, 14.91961649477156, 2.169858352883873, 3.6909814700833254, 0, 2750, 8, 6, 20, 0]
  - [28, 14.91961649477156, 1.6632317114792425, 3.064070188155291, 0, 2888, 8, 6, 20, 0]
  - [29, 14.91961649477156, 1.813617876969924, 3.4188028231745964, 0, 2983, 7, 6, 20, 0]
  - [30, 14.91961649477156, 1.74099046916156, 3.44163646678842, 0, 3074, 8, 6, 20, 0]
  - [31, 14.91961649477156, 2.2299997318029465, 3.742169813838569, 0, 3170, 7, 6, 20, 0]
  - [32, 14.91961649477156, 2.1687355795144, 3.4896990623864816, 0, 3268, 6, 6, 20, 0]
  - [33, 15.693228071156218, 2.055068475855794, 3.5712124850336653, 0, 3390, 7, 6, 20, 0]
  - [34, 15.693228071156218, 2.3467538110797808, 3.7924896563225396, 0, 3467, 6, 6, 20, 0]
  - [35, 15.693228071156218, 2.1149366399099043, 3.840738970716263, 0, 3576, 6, 6, 20, 0]
  - [36, 15.693228071156218, 2.1667192314247865, 3.9054411494557844, 0, 3667, 7, 6, 20, 0]
  - [37, 15.693228071156218, 1.6268917434393517, 3.1316853079368427, 0, 3768, 9, 6, 20, 0]
  - [38, 15.693228071156218, 1.8937103735242922, 3.4699637835880037, 0, 3877, 9, 6, 20, 0]
  - [39, 15.693228071156218, 2.151097704016528, 3.827799246523738, 0, 3936, 8, 6, 20, 0]
  - [40, 15.693228071156218, 2.276414086035232, 3.608424316584615, 0, 4067, 9, 6, 20, 0]
  - [41, 15.693228071156218, 2.1268182847902635, 3.563662890406303, 0, 4165, 8, 6, 20, 0]
  - [42, 15.693228071156218, 2.1098220139553745, 3.5913866318760324, 0, 4274, 8, 6, 20, 0]
  - [43, 15.693228071156218, 2.2704184728591885, 3.707868257789955, 0, 4349, 8, 6, 20.01, 0.01]
  - [44, 15.693228071156218, 2.408212682505287, 3.835908699899519, 0, 4464, 8, 6, 20, 0]
  - [45, 15.693228071156218, 1.877359579589992, 3.3160465991382546, 0, 4557, 7, 6, 20.01, 0.01]
  - [46, 15.693228071156218, 1.7966279010182165, 3.4978950844046777, 0, 4646, 6, 6, 20, 0]
  - [47, 15.693228071156218, 1.600692694269264, 3.312326555414219, 0, 4760, 7, 6, 20, 0]
  - [48, 15.693228071156218, 1.8966358483748724, 3.3797928270890116, 0, 4844, 8, 6, 20, 0]
  - [49, 15.693228071156218, 2.2408877228730306, 3.754154502467615, 0, 4955, 7, 6, 20, 0]
  - [50, 15.693228071156218, 2.0240987590433193, 3.70992006366505, 0, 5065, 6, 6, 20, 0]
  - [51, 15.693228071156218, 2.3124276153629824, 3.91767582161895, 0, 5144, 7, 6, 20, 0]
  - [52, 15.693228071156218, 1.4515827056320887, 3.364315147803321, 0, 5225, 7, 6, 20, 0]
  - [53, 15.693228071156218, 1.425372437222198, 3.0120382660048373, 0, 5336, 8, 6, 20, 0]
  - [54, 15.693228071156218, 2.184959486182967, 4.044266642215744, 0, 5463, 8, 6, 20, 0]
  - [55, 15.693228071156218, 2.055700986588467, 3.6934035722221865, 0, 5530, 6, 6, 20, 0]
  - [56, 15.693228071156218, 1.788162753096749, 3.4323054285558987, 0, 5641, 7, 6, 20, 0]
  - [57, 15.693228071156218, 2.0778787701775667, 3.637816610667379, 0, 5729, 7, 6, 20, 0]
  - [58, 15.693228071156218, 1.6807578091492485, 3.404909601763592, 0, 5833, 7, 6, 20, 0]
  - [59, 15.693228071156218, 1.646586154542098, 3.3484303997962566, 0, 5939, 8, 6, 20.01, 0.01]
  - [60, 15.693228071156218, 1.3677644277864192, 3.087688244461303, 0, 6035, 9, 6, 20.03, 0.03]
  - [61, 15.693228071156218, 1.4550697025987787, 3.095703524121842, 0, 6139, 10, 6, 19.89, 0]
  - [62, 15.693228071156218, 1.8193281333361608, 3.3099662202410842, 0, 6224, 13, 6, 19.98, 0]
  - [63, 15.693228071156218, 1.4881471233509547, 3.219691191765529, 0, 6333, 10, 6, 20, 0]
  - [64, 15.693228071156218, 1.8510238329199908, 3.4828245190346316, 0, 6429, 9, 6, 20, 0]
  - [65, 15.693228071156218, 1.9940200341949676, 3.668135385097494, 0, 6530, 12, 6, 20, 0]
  - [66, 15.693228071156218, 1.9200670599977625, 3.4500992059484976, 0, 6623, 9, 6, 20, 0]
  - [67, 15.693228071156218, 2.029089581969693, 3.5495225882864427, 0, 6725, 11, 6, 20, 0]
  - [68, 15.693228071156218, 2.1530159411593086, 3.7441449387298125, 0, 6872, 12, 6, 20, 0]
  - [69, 12.277497618419673, 2.050522096491352, 3.4897640810013013, 0, 6936, 11, 6, 20, 0]
  - [70, 12.874108603624972, 1.3584164200195135, 2.947517440675053, 0, 7038, 7, 6, 20, 0]
  - [71, 12.874108603624972, 1.4610731757384279, 2.826659744648865, 0, 7120, 6, 6, 20, 0]
  - [72, 12.874108603624972, 1.5649618154542744, 2.9576585966802313, 0, 7219, 7, 6, 20, 0]
  - [73, 12.874108603624972, 2.0155277625331247, 2.957217566238281, 0, 7300, 6, 6, 20, 0]
  - [74, 12.874108603624972, 1.3383001027480261, 2.424270508057016, 0, 7400, 8, 6, 20, 0]
  - [75, 12.874108603624972, 1.5836037346320075, 2.807573909885225, 0, 7500, 5, 6, 20, 0]
  - [76, 12.874108603624972, 1.9422805071630134, 3.0849335772148474, 0, 7600, 6, 6, 20, 0]
  - [77, 12.874108603624972, 2.0217917820709914, 2.9420109337222975, 0, 7700, 8, 6, 20, 0]
  - [78, 12.874108603624972, 1.4355667673017312, 2.7102183384518157, 0, 7800, 11, 6, 20, 0]
  - [79, 13.032421141054794, 1.329953644389772, 2.8494682738984793, 0, 7957, 10, 6, 20, 0]
  - [80, 13.032421141054794, 1.2281889325733004, 2.633994162246803, 0, 8040, 13, 6, 20, 0]
  - [81, 13.032421141054794, 1.5018438746222509, 2.6747588783085625, 0, 8125, 11, 6, 20, 0]
  - [82, 12.874108603624972, 1.4246553489906362, 2.7368573310083684, 0, 8200, 9, 6, 20, 0]
  - [83, 12.874108603624972, 1.4399779448276626, 2.694747183495267, 0, 8300, 8, 6, 20, 0]
  - [84, 12.874108603624972, 1.598621911164853, 2.8241056246293232, 0, 8400, 9, 6, 20, 0]
  - [85, 12.874108603624972, 1.4073896984479586, 2.552165366480746, 0, 8500, 8, 6, 20, 0]
  - [86, 12.874108603624972, 1.3828945742385212, 2.7068873895862997, 0, 8600, 9, 6, 20, 0]
  - [87, 12.874108603624972, 1.7461725639022714, 3.0172720422129786, 0, 8700, 9, 6, 20, 0]
  - [88, 12.874108603624972, 1.619921344668969, 2.658465401886911, 0, 8800, 9, 6, 20, 0]
  - [89, 12.874108603624972, 1.8549278887535703, 3.1146964106645805, 0, 8900, 8, 6, 20, 0]
  - [90, 12.874108603624972, 1.901358754386169, 3.0916003588632575, 0, 9000, 8, 6, 20, 0]
  - [91, 12.874108603624972, 1.5513787222642281, 2.7158381687417, 0, 9100, 8, 6, 20, 0]
  - [92, 12.874108603624972, 1.721989991212701, 2.7676854987927735, 0, 9200, 9, 6, 20, 0]
  - [93, 12.874108603624972, 1.6081843421406286, 3.057468060983999, 0, 9300, 11, 6, 20, 0]
  - [94, 12.874108603624972, 1.660041627918126, 2.9650565616347793, 0, 9400, 8, 6, 20, 0]
  - [95, 12.874108603624972, 1.5872930678451098, 2.906106363984511, 0, 9500, 6, 6, 20, 0]
  - [96, 12.874108603624972, 1.7666482518427657, 2.958904535377976, 0, 9600, 7, 6, 20, 0]
  - [97, 14.94121074567162, 2.4233893254159016, 3.4942206073267017, 0, 9701, 6, 6, 20, 0]
  - [98, 14.94121074567162, 2.2149458821124406, 3.53298153398393, 0, 9800, 6, 6, 20, 0]
  - [99, 14.94121074567162, 1.605453832220976, 2.905585169491736, 0, 9900, 6, 6, 20, 0]
# checksum 10a7d3a2e9bc605e
