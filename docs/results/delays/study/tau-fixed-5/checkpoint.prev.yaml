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

rng: 4369947287526715265 18013612900393712562 5303854728906327591 10216188832715836214 3779263924849788105 13070366810580871726 8541352933562240213 13964971680267453748 3638908422406252218 6551969619722921712 1786387782940486129 11238082812391383659 9400275597624886281 2267709599198900025 5698435154218693574 4332380993741841457 12382123922417728334 6489766324580088824 11351857795522622639 11299880423289662407 13738369630881524206 11375596287649034732 12182282867478858850 14379083526040071811 10174207115502719985 5034722869597738121 10221060752059304488 17552869979433847443 10622885643129009275 424707625760093716 9366066181962195168 16621989321818494489 16104312392673196776 6435165416816102617 8591439323708218642 9610925602398654676 15976858807408912447 11366810856210067153 14609757991170816443 13670626628391823018 9069043045663521246 2976384050765546239 9490289960130992007 15792397893749110193 5143743228373842205 8705162972425449009 5021767012040596875 8801225985875639854 17004442421476781240 8842634426008098058 5783910100812542652 4983352958170329637 6109032584705762712 4660799278771502821 6379503984780001187 1430024122314058347 10568559234616142477 15987982133593926588 13576026947744494092 17029228644261675331 13538498744665829701 10914914145188852162 14934561410713587393 17726364370716786562 13882855120976431572 8721871149648285550 3384169289617792399 1705597415824180302 3372806012583978543 1630108734973681826 16732826883102225941 5342132156839171329 12110380721104179197 9701351891515808075 10316089069855129929 12112030726823252653 17784717963869014631 4473108700359489835 7018829390524379802 10544338490262910293 998947913734534046 13464330565579005721 8420179249530814774 1349371310954994943 14562437169091101292 9820285531583208327 13441219002790567192 5993226826403145533 4933512806347009469 2965267082782689388 100480770606458207 17379448651266748275 17349627438791449926 6822961785666261943 3170351174553854975 14587984745252551762 7573437817118427394 16593050074063803267 6330303917670802435 98041011710892251 106416048406432011 4370489683820125317 8260090390650294159 14255875724217092565 147779586782782110 10068891859171674137 16862882351582520232 6570008163583695340 14983399596375533480 8180447202531610206 2308689167843254594 5539892116225446209 10747407020985483924 9167206751341010824 15780518976529391584 2149716967205197349 17932830938671778734 17699107723819251980 11107033831637453606 17185444849007850571 17814817648154405061 6118965664587066844 14947895665373852536 5422130508309050256 5800923130803266855 7073719015346192401 9368968577001081303 10203657243400078508 8739226706507961639 16716761786869358609 4956413932701976482 17135611378863958340 16022237603549795817 17167762941790468609 3531129658901649932 18121419278578686904 18073755240581733427 13726995684342378472 9243585820996111692 14182893466978332726 10115601564452053255 2004398514189251954 1433482354254855546 16930733652410465676 3183286533086545032 6797908379361912088 14539612509323312497 7296487596055745369 4384354886804082579 3150197563234881351 6716581802165048185 17263959475966085576 17157966971066888255 9408968450039259528 17823049141834327192 2247105897852794854 7392196182233395918 13106060785019925038 15287668543069826790 1056467368155334695 10128509153128822932 12109055106471616658 11100883331380509073 12835490236744408817 7673917690361525560 1683981495800503112 13168131132440969908 591398218216440093 12898057404021749600 2373705214471805494 4426699600265101829 16034227367564263399 14283290426494163309 18280291680128991998 2524060567454940217 6960749352531120975 3192280489646415439 16017523326624944531 9791618376041077007 965224268783811465 17596923760692895933 13538280800873921444 17231089466476281472 16837845613216082205 15217337924493560986 1525995550249025237 11242462033078008054 12761562840943769079 6473909951509653172 7402771828751110402 2326560263418366055 18388925358804224156 14268390332860532297 4555589363277453102 5862820895111902114 18361965411546836389 14672143183509093517 2471697710348317745 15667823125197583160 3071168202431854595 9910243565134405148 7582412077131078123 16170635059522504336 1240033361349652103 17529820068113988708 5318226997392256289 2607627848664905353 13404829090272170295 8196704884319125573 14780956169845049835 17918310401216130271 10023815377900045931 13665056333551410631 4216592984039308107 10678901747238361123 9258018042147927103 3813138522107142456 15321410726951800149 13052028134824299876 15742400406808427925 2254205434996908511 11656320221459016965 15841388627975919513 15355501608454883701 14227963903314370633 13985052819533985663 3196873325872041381 16178735006648261754 1484383427328370280 1936404435562800243 15549006883072396440 11365350190426062850 9568180699878096267 17114472122303900044 569414454649865742 11520991761524214576 120273291649374615 13965899573921356270 1861271964177287508 4348779911010216382 16817718037376168998 5359107189835771738 1184780304819017982 8290024195092342905 11796817699665694671 9814474949783779115 16565908815414661976 4553355591393825815 397990645368227363 6625839985479000060 15236215747231919675 14547915083521728880 9614504874161702553 17331848342960507193 3742638887873130784 15413392106828204443 14166915720806199321 9542297447938085025 16761703523602280193 14157561154743305891 4909150730268288911 8047373130440541855 7186225487772766120 874557391513010983 10042086430262973390 284583951247185301 7411609927867510401 4776841888081216329 14277897504145529159 1603281668910388128 6551008560911139688 11891395087921267511 2085993542767522351 1949481767273846929 11093980025597987628 9406124986650584632 4886844590826466449 5191858510830400940 8322040938957841841 8792468023688490722 990811828998951107 11995890774937413560 15005397154058742714 5111174579143016473 15986469380164618646 15593732362060256882 6713232874266485439 2339139138312372985 6617737046879846656 18115305253967512532 8728122043284399193 10282657101576791539 15217136860029501823 6172049937944756534 6806279635506294322 12043692673167408850 7152778258262968377 5560862014018958878 16510009150610291805 1918302119438089650 7732127950217367975 14272735814611981130 18323061273558421479 5227521713634320843 1431946432173936735 11649250153693998356 10903698456599877824 13982111271388085037 4185938628155539239 3445103574713868411 8638637818073715116 11934775979824544207 96
next_genome_id: 10000
next_species_id: 180
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 12, 26], [9, 5, 21], [10, 8, 23], [11, 6, 25], [12, 7, 27], [13, 6, 29], [14, 7, 31]]
  splits: [[0, 6, 11], [2, 5, 9], [2, 6, 13], [3, 7, 14], [4, 7, 12], [4, 8, 10]]
genomes:
  - id: 9900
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
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9578060583198487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704230226198983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7182092875946674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8378085110042401, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2497024717461116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2119729295955099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2330127058407188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5730066674329911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6398906112819784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.656510707817736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8305836401365025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0704643310476587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3323124138812645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3174334068084361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8125794370979165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3913522589279499, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.381760268508366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8895954923462175, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42732384921510413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9578060583198487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704230226198983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5841931038505317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7966531102913594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0044576950722697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8125794370979165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.381760268508366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8884077983848089, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8895954923462175, enabled: true}
  - id: 9903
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
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9578060583198487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0992835861752557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704230226198983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32215200743842887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8602382532799702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7891247782140762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05789218427579468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.459899533513624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5036753325799915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5559249275367666, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2497024717461116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810089246619898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1432065485919383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7021222761195451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.656510707817736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3568946184909762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3174334068084361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8125794370979165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4564358607867152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2502613650065815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8895954923462175, enabled: true}
  - id: 9905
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
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7919346201542593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.925404493353918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5270679677380927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4885712352586666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8533085107164275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704230226198983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7965782673434387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.218702286865892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7642542469647156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2865354447238251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6557328529393668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3766778071924997, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2497024717461116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42732384921510413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.528249124369953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07828845862931466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9189818046394002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.656510707817736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5750154472947588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7966531102913594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6164885396884713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5358002145090077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3174334068084361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8125794370979165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.381760268508366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.442597411401029, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8895954923462175, enabled: true}
  - id: 9907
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7722130747302338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.313994915187804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9416098441969227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2952562954204725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.008431083409247697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.023314917105061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.523399162518409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4596895233582161, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.862158276181785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810089246619898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4898227799415746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7021222761195451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1987553338290695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15301923004109197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3568946184909762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7182092875946674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4081651573188843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7483460146472872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5290545862385204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9261119983858599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19603632857637177, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.13548804757159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42732384921510413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.969623074891129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7015397902559045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.470549142158769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4006129661691675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.656510707817736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5750154472947588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7966531102913594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3191627388959404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3174334068084361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8125794370979165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9689837299744004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916043854707122, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.862158276181785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810089246619898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4898227799415746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0656072484730594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7021222761195451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1987553338290695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7800791893779518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04856198650690835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4140262021338619, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7182092875946674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1819570994709592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0448444720265238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5290545862385204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4043156597970031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19603632857637177, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.83752447875084, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3980575411082279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4898227799415746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6964611750927703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7021222761195451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6491506583777626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45244121875886434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3568946184909762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1029065943644971, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3863120256475852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14604534271355551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8026214870697013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.516081993214941, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5290545862385204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9288955615324919, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3795653453157929, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19603632857637177, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6877722610947649, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5931598045163082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3329365867941854, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5404802964631301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7104829785635145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7724076413065852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7964806118049329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4263065593439094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0878139568701086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27930747521703614, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9551917893417502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.066837925674773, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5931598045163082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05691435727116548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7733867342866166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4679659213100016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2754002304438019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9889814906592824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30919979925352126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5976531199751418, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21638225280774326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.097352344606763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5648090105655816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.456922749603295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3457275533816804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2432407093148905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7352311278220993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5931598045163082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42857894735679525, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592708717674118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.227822555125203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7703982901676147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3286375158635426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9499785507530756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6737485571428703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8803478921261443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05578909841034513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2356478579648082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5461505890436327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6673634271216284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09403208127047069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1333746286416124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3828971451003123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8978903612324132, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.880059342837358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2232508659491446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48118505240321774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2751685185179646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07274640508684252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6584505943960243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23894016354313874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.39269430639455105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.134129771117049, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4095063413459616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5483043445836495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.202513082185571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48676910910890653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8131478935775274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7511722280402132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23119446346003472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09481835433036268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5931598045163082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6581870180258342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6604284024286526, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5398890722600588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6572402309196783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0361283260588847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30169906489764675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1552066900117084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7302215174462672, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.850041642289427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.463766390296318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 9923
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6592909779175192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0361283260588847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30169906489764675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5970068692706991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.850041642289427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19294476625164003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9977220274318128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 9924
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4895575020622434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21549665080704705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4439903275852077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0361283260588847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30169906489764675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5970068692706991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5338850080442095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4624864638313122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.3373617140343725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.238157307841321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.376833378596505, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15733789873908832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60928832712532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5524702942350408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4696148053895516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30169906489764675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5970068692706991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8971843301730456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0535326853836113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2652224990153903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4740385102718888, enabled: true}
  - id: 9926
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7704920837837013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34576736454357976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4568540640419291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.105183031964849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9977220274318128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4248679970167695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6241993518867557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1033098735403872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3253926975638075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.953494230799117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5327465300356492, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2725466804409091, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1452829808236964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.173290709755769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.458103485814129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8136519431056435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.094083660274594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9930133204897493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12850504568782817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3916507931420423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.493460308932419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0121081189554895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2284394442745742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3635994183507605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24693469380140204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23019884732005413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9771371502963735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.953706592115571, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6175645380214028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6851937086157638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.017487499128334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.454920220780945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.056359071176181164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.111454525397379, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4412201739650157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5382964191219946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1984374294922673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9493831726680697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8297531611591404, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0547807639406654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2097067851602996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8501841441250746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1319082553699404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3333107087584017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1660618905679989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111985847002746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6607579639297299, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7087118665245256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22398853766261784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.270624203635558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4482634102693512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2360134391161117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2959558497343073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.03527051261749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0686685651452925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4206074272403813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4753355324539128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.995373825826664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7010434951755469, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6812672435053875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04434185119421466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7946874597300133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22921538945013253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17790763898419482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6138960527901514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2631269012684813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3035489545660964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9081668805981218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06265472336548356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5117063095571085, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9402967347670259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20483876901150544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6768880988451565, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9735843976217189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.001300726332790214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.629676649848313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8187971032578765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.381266926517653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8193678853389073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08973832578472327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9209316445163056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2707934990643834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9034834176372709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4445523533703396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2959095470349102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1123419376404824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42252499400696975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2640098929920256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.111210736125196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20932788946062392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08805669982606978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5571985441718983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3377735653583469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21413690675880487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2197587414948114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2648635974134046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4615445993123513, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48527058821660185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7092133610671754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5725010114891316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.050773134802650305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0700136917435437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3989503454291023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5469504233948528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5110546900722297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6772802134726196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2074944193223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4084679536589186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6370762501450313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.656089733845862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.023367985467564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34001498917565964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4753541340220644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7951936499662579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9709355654002763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5414353340198123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7341974738070842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013771590656579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09212275348169323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8312271710122694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4583011597197053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.824545762600687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37843190290780176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.412886150546684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25800608939507136, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.091328815228052, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4431643337297206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6816982422154978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.234343112416667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7294629303515463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9941342158838854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08874263352757211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.004972378704479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2342152444945373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1800139127360165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9186255845073421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.691143088508246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.013345892649317181, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9555425972285057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9109340327558325, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4294027816167487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.37720193971661287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9805205534870711, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7639045544075562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.654595594771291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4431619069804347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43201572708424985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25419880651438465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.801505747478657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.610274267566602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.101971839042262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3216872988002268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0550870188833477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5183216458866703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9993273302353323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48790379447817955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2958973042014845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6664589259648739, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.192885866818418, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.831678593006911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1774215523545353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.428443841708731, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0288013519152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6280222404868634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7885299930411296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.897840648986806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.346822847393044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7397283812231217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30346016982394297, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33044007417209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.944376332692002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5861313921514193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3307052225632154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14689657654658556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21150745344446759, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8633323555130177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.933590814972249, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4634307637319809, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.387013980754708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.602995788647366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.717486222287125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7260723018679176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19652639704650499, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5431668251786175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34286401175766423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.528513538751369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6111973521211898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9887205791404257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7548800193235222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.385918809721942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6731525403521467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2387327206903813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28174822861346716, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.616945974256168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7769737968079407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26385478712488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5645702513340471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2037377002787319, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12044185149443751, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01294440050325868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9087471511936984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7240246299208217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9434803021594584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.557559126263181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4751223903068136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3216395935413392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8816442428114124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32945648134470146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5824980551798506, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.312428185309232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5098804513280664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9933918311387029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.761315369915176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3410630910052277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3015761911284739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2362243463149696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.357324479533607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.714924963841058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0014881761404504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.329636590717281, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6990111019716555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9216453006337755, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.043129303487651136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3430749572184766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9148628910404566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5750154472947588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4229002166480124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8116811318133923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0914289608330217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.313994915187804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0453311188153243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4790325303502903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1934527331795244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.422911117868371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.033335107511119344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33180668327888385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6002668481903003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6887116922298999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5037183869674393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2451638886419825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07064840877567047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0396854327824283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6601105689427762, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7098829057872313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31793525039427817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3773302031054904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9207936186050434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2758996306040085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4480773263532031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0090488852083697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06184168904803474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1938193417521027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1819353588164143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6247607430462571, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4981959118150177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08359102660233417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.432673777876305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3093570093419005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7080611027553758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0188715193812659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49608727765379523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.486760964865296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1819353588164143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6601105689427762, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.043129303487651136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3430749572184766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9148628910404566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0238364016620283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5750154472947588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4229002166480124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8116811318133923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1784666468314247, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0914289608330217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4067193363394501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7599488735996922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1596735479099394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4790325303502903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8948045735073293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.319978885725502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6002668481903003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7093386352496718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27973331317461536, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7514871103440006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07064840877567047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1819353588164143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6601105689427762, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2333331809607233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.995821862121523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.725877021767134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0188715193812659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.062247079899883, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5649900549970845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8000824801753992, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4981959118150177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.639350847819653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25943686894827367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.444434633213714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3672754488454146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20428991056498982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4453718083950358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.486329370277607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5009986417721202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36698871297919233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3929332976567426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09533725653032366, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4981959118150177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9017161924412065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1596735479099394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.864369439318087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.422911117868371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103336790606215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3945215931326461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6002668481903003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4853341827019051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2451638886419825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10517914758971392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0396854327824283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6601105689427762, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4981959118150177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.043129303487651136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7909203474886614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10778293797822025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3699192292973361, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.006322623194568944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7593749047636427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9251021385373686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6601105689427762, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0340598218990515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9148628910404566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.779387271234805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9450712270916107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.064042692884962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.021906438467794054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28856752174865324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0915666719447783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3048621258258724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6601105689427762, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4981959118150177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1685386468038199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.392221766424304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7921988690292694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.464839551137592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3644808015781655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4345548931813787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7934194328162913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.772128134260437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36783462370377895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0188715193812659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00543824794147596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7363291719981375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.550679818492008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03198887266079939, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1819353588164143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5935774015720259, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6601105689427762, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.328616904123579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2181265938244103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.397216415230993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5631723867719766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9902357338952329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7214101003295306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9883991208090406, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.328616904123579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2917052600421024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2181265938244103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6869860045087774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9510393632500787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.891780724466077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6226940665532354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3183471331399821, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4104720591745954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5950377410886551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7214101003295306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3382299633413606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4130895393365147, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4146512240652545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.328616904123579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6247785444461373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6117635874905745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0529189310534557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.341752535188663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6120144111541292, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8276666643086927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.756557229135448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7290277145694826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1658917954964754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6207327596503334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8788087880802197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10523381606143845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1473478231589906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8243006675268572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3009257475244644, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4670951991998451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3169157814265247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5644242573509075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.307419539659418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.931142387890523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4802910978541113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6735630234204097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2594248642716819, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7193797618379265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8220514564556183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.701780984656165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.487060626681741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5666525910426919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4380390313228792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.652956023389039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.522387516684831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4104720591745954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20902396952104163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0646422242159164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7192695764614183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0260735272259798, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4794080380693098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1551178648692377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10547396664995656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8915774812880317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2497200487475282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3744123121205916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6395209802329763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.262152514574101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44343988710561605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04138035299811982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4670951991998451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.104895575585151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.224465425575187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.232725436061015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0195218771535899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.048540833607337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4629601886875532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6316899405787113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.254227141235724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21396605056362294, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7963440772617854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7738044047015115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3936303095064875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5666525910426919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5756526500274515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23380926035315164, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4145766691658945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5156133315011133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7214101003295306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5564191206243287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7822707202272434, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.076530688359065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8220514564556183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3936303095064875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5013523515272864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.393235074296965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9738236843232488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4145766691658945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15149608749658028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0646422242159164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.328616904123579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8127187714338997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.104895575585151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3923605609853023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5631723867719766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.410962398561479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8112415529510786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3294793832129578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0782550007794167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18187064777934453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4104720591745954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5966398536908417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5844751778681672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3727892554033434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0260735272259798, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8709390530183505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5763308368513491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3095086291337964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0188042958804595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7690599906841847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1223280050442204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3085480081291934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.393235074296965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3387704293244094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6425170499310091, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9615413369838981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9806524902284899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6950937910257863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6820820071413876, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09540611909737343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9667935488885462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.039188705255197354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0033476378601302453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4192037051578272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.508951470960926, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9667935488885462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6579969685142215, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7936243929702558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6464682140711706, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2155176638091216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5588356797919116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7709881873456244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3874829828642676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.508951470960926, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.058215145289930215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08506614250211397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1987617332598086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2194040943410991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1894846938411328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0900234032261604, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9667935488885462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05273581934829907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4386471239798855, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48240700112913526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4002971354403666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.239371130975746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7924943337156254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7618330481921066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.194767355061112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11664035297992628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9746863864582851, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13546157887765423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5081907007319639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536177816983066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4440491389506702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46853770641926684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.454753201430817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.610179141337489, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31833658250668423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144121120855187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9667935488885462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.937466505432913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7031469662622429, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.508951470960926, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8956059885333749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8703854246175462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9026038712948217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.508951470960926, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9667935488885462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11182893704795105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5640614109781947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2202859019248162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.178226046274469, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6294368842431827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8947963133640473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3069051224093753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1639791494990952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.59046867479648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19397244223845944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2503683297592998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7414147472393751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6587787925473823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.508951470960926, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8663541756095063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1778552948451044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7040881620972281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9934272669306126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7944343754970702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3896066339660207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.508951470960926, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6403714157169826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0032272594656986356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.050060488566393335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.024409824409861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.439857404915535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.009846869803961406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18452207104154347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.307918364786393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.073093314548308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.8245906185977008, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08774599920900755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9268066263052458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.601001699014795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7264677768752352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.004998856762525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3828710653642142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.576487211391735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.325942211883532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.508951470960926, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9667935488885462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7257780908578946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.059184233030099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5850837142020987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7445515438750009, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0871693105971363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47621024975114945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.3126917233751834, enabled: true}
species:
  - id: 32
    best_fitness: 10
    last_improved: 41
    created: 17
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9928, 9931, 9932, 9934, 9935, 9938, 9939, 9942, 9943, 9945, 9947, 9948, 9952, 9954, 9955, 9956, 9958, 9960, 9962, 9966, 9971, 9973]
    representative:
      id: 9805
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9134598920358499, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6398906112819784, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.305709202358229, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3124000436387723, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9654193027629485, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2957896093245913, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7182092875946674, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3019453831736116, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.13345484076929104, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.4219753419398597, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.11555780337398922, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.49787901862259987, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.264971380328976, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7248202493409344, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7244511113775223, enabled: true}
  - id: 141
    best_fitness: 10
    last_improved: 86
    created: 84
    members: [9912, 9914, 9915, 9917, 9918, 9919, 9920]
    representative:
      id: 9825
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.712405616302063, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5192793534948812, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.736429060442715, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.330171840334535, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.602745330391671, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.12257950845059762, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.12645440310836475, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3497675877733555, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6863443525246988, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9862982369946613, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7587558674237999, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8857794117131124, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2663322268958552, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.677807724196273, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2453642921773485, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6984628018414163, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5655849833572655, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3538897824689222, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9239913571218632, enabled: true}
  - id: 151
    best_fitness: 10
    last_improved: 92
    created: 88
    members: [9922, 9923, 9924, 9925, 9926]
    representative:
      id: 9828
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
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0685552389810793, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.1771332384686637, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.577087586546583, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6211062141138717, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2841338196958887, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8108361699889073, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0361283260588847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.30169906489764675, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.23240925379652788, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7750115439175587, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5970068692706991, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4758416531469911, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3941028755520569, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0277554388913581, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.9119472519961977, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.850041642289427, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3775907022036121, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9977220274318128, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2865545716904044, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6961327563518342, enabled: true}
  - id: 155
    best_fitness: 10
    last_improved: 94
    created: 93
    members: [9927, 9929, 9930, 9933, 9936, 9937, 9940, 9941, 9944, 9946, 9949, 9950, 9951, 9953, 9957, 9959, 9961, 9976, 9979, 9985, 9986, 9987, 9989, 9990, 9991, 9993, 9994, 9995, 9998, 9999]
    representative:
      id: 9831
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.04675742576317134, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7793960060242668, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4095139852046517, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.151408451851474, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3985787072612088, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2656885561113769, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8116429393540727, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.14430218065751507, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.45441901424672, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2539138783492874, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6560774809659223, enabled: true}
  - id: 164
    best_fitness: 8.750622197702729
    last_improved: 97
    created: 96
    members: [9963, 9964, 9965, 9967, 9968, 9969, 9970, 9972, 9974, 9977, 9978, 9980, 9981, 9982, 9983]
    representative:
      id: 9844
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.16022194538396, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.043129303487651136, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5876275380494413, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3430749572184766, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9148628910404566, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5750154472947588, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4229002166480124, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.35257627568482, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.07531075432103296, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8116811318133923, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 165
    best_fitness: 10
    last_improved: 98
    created: 96
    members: [9975, 9984]
    representative:
      id: 9833
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.076530688359065, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8220514564556183, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.828977193496396, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.40079493712780184, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.3936303095064875, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5666525910426919, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.452157133863091, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.522387516684831, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.134724256441038, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7152913054396284, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6964980836463064, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23380926035315164, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.4145766691658945, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5894871553676355, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7214101003295306, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0646422242159164, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7580129655355572, enabled: true}
  - id: 177
    best_fitness: 4.297536131056311
    last_improved: 98
    created: 98
    members: [9988, 9992, 9996, 9997]
    representative:
      id: 9837
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.157406040901292, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.026848473382950995, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.7380548398424476, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9667935488885462, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.3280675055450173, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1345436655691103, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.950980125966791, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.4372912801802347, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9877844561733234, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.18627319641885975, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2133229972011485, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.11408627146757952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.1561862783208414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2255473705922504, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.34907635406419923, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9363848231012815, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4259912820341296, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.508951470960926, enabled: true}
  - id: 179
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9913, 9916, 9921]
    representative:
      id: 9913
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0189395975308835, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.7126279094716557, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5404802964631301, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.7104829785635145, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9200261336232294, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7724076413065852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2637354254600421, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.21246194964445317, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.915444068250005, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7964806118049329, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0633094029685797, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4852572145254852, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.334990481894736, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.388169486056622, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4263065593439094, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0878139568701086, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.042211498256898156, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8079236697323844, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.27930747521703614, enabled: true}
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
  - [46, 10, 1.3161896929648282, 2.2804622160413706, 0, 4600, 5, 6, 20, 0]
  - [47, 10, 1.781175575110926, 2.422946324209269, 0, 4700, 6, 6, 20, 0]
  - [48, 10, 1.6657789749621716, 2.614850631840068, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 2.4185164165263386, 3.1710098556206967, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 3.079161157490059, 3.4057814067298127, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.7550167442170124, 3.6105012445490594, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 2.5176463126196116, 3.4690347435953397, 0, 5250, 5, 6, 20, 0]
  - [53, 10, 2.648575362978134, 3.4404439829129223, 0, 5304, 6, 6, 20, 0]
  - [54, 10, 2.297611538954502, 3.18769745315948, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 2.6264610466054314, 3.3663101933290394, 0, 5500, 8, 6, 20, 0]
  - [56, 10, 2.9426224076825487, 3.6271659647474697, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.442664175652197, 3.2706768822596444, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 3.1507201813332997, 3.7773047534525848, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 3.1774016955648094, 3.7579958271981977, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 3.400622007136203, 3.808350545010881, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.7890519941049887, 3.5560075534326394, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 3.1128200222315496, 3.8467901124980424, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 2.65709407271412, 3.907682577954953, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 2.8406230578550535, 3.6573018495991336, 0, 6400, 7, 6, 20.01, 0.01]
  - [65, 10, 2.8622094650271617, 3.7112045589132197, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 2.0530465558930047, 3.2186325471549426, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 3.504038975122013, 3.6341925407818723, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.5998867744068854, 3.4467752513829693, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 2.164776165795677, 3.195195773322193, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 2.5391665180708967, 3.4273607359479503, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 2.694358219806118, 3.503205235672915, 0, 7100, 4, 6, 20, 0]
  - [72, 10, 2.609585338744409, 3.634885739666564, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 2.4907782022777045, 3.2912172908798, 0, 7300, 6, 6, 20, 0]
  - [74, 10, 2.3673575259884583, 3.5028455651704635, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 2.773888341676852, 3.2950686546225154, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 2.276189560815185, 3.426329531938125, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 2.5693052432934937, 3.325020195127159, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 2.651394481532031, 3.4094370088198045, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 2.9012588154210137, 3.8055347514626914, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 2.8827621431352486, 3.7074231539564657, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.9807615839577988, 3.85644300376477, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 2.730431167436508, 3.5990511317977654, 0, 8200, 5, 6, 20.01, 0.01]
  - [83, 10, 2.868451478102458, 3.7045666731839453, 0, 8300, 6, 6, 20, 0]
  - [84, 10, 2.530517386397881, 3.6380717823730357, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 1.9802216255422322, 3.3301228804171106, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 2.2292787190115706, 3.334843906897752, 0, 8600, 6, 6, 20, 0]
  - [87, 10, 2.6923395817251135, 3.3455751905200835, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 1.9656418495415426, 2.798493258977312, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.4123649349101424, 2.89113686138714, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 2.9720424473951135, 3.5511820592867407, 0, 9000, 5, 6, 20, 0]
  - [91, 10, 2.7254954627846013, 3.3964490500204896, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 2.4892172555757544, 3.2177722218663622, 0, 9200, 4, 6, 20, 0]
  - [93, 10, 1.9587980766439685, 3.0617662436823787, 0, 9300, 11, 6, 20, 0]
  - [94, 10, 2.6280068396523744, 3.4376146354860517, 0, 9400, 8, 6, 20.02, 0.02]
  - [95, 10, 2.327334867214533, 3.251601357190059, 0, 9500, 7, 6, 20.05, 0.04]
  - [96, 10, 2.4662060122828664, 3.373541954931043, 0, 9600, 13, 6, 20.01, 0.01]
  - [97, 10, 2.1595795006613696, 3.386518921215206, 0, 9700, 14, 6, 20, 0]
  - [98, 10, 3.0852904689718614, 3.640720629465625, 0, 9800, 12, 6, 20, 0]
# checksum fnv1a64 27a10d139ee65745
