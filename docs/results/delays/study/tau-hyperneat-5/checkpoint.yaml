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

rng: 8827919776066334240 7052540679039589538 14684392525792499952 14774500576488579576 9248035197237545463 17536683813653793915 16677482236958307783 3499129743853352987 4614737870592408956 15031013992455243301 3970825308536419124 9549901271048199972 11091616871805242893 12469933754863794238 11112222616178803424 8905433305224831825 14891475249002767044 9118502014667829517 8598997832109638700 1969685262500668 5065559736988510494 13346788141237783251 5141553653413282435 1810533516204068508 1038517852323101120 16003942078621951192 248257817095992293 9148411259312441840 17863582337036988098 2003677262317246503 2220161762040562442 2854436094629709736 11195417058176498164 5255575053107423585 9363016012028427772 1338442917581910531 12362751945581025556 8319767494238148638 17715022083789569173 748250331350653192 17452440209932337988 7818809036506535255 526216020241008362 10146543267933330120 7128193447938818569 6055466403924367145 2597285458556980696 12306090529231243024 10728464284594885746 12907191566295418762 4596462370275008102 4908862571544928550 4273052446836060646 17861362897041430584 14628982342316878332 11311463113024661501 10781768091944880216 1275965602624903060 8052968511997420233 7678655311173565406 16381062802940152771 6558096368089192872 5943801923326688900 10076927700312380504 528593299986558144 4060364234681618073 17850557470967731971 10682026935324208275 8157619855951843562 10461273457088806997 3048430921734644779 4803825865392015404 13837962829733137103 9018580607298041905 16550176926702134104 1216650021677561281 15175856848628087539 8611346317402582094 6492295346004425884 17719267066518151528 16668585260751189018 999352900745548229 4325740967859367146 4884656873418398726 16417009216834946661 16681110315430392776 9542100483250254141 12516742386728331291 10856934811875966799 13365498046783591569 12178248122101097004 3612452556209022696 14825204561277236758 11135815902362352632 13295312975607912557 12381181982689957354 12704391734465484533 7388189529349436604 18360130732004832619 16031604713227201009 1646095552302443218 5673020690329098602 13782503461182110459 18020356195542779201 15785367122840765741 5687821448579731119 7065533296096634387 6845090466303211368 2720174250888173892 5291505375819288028 9094409670956052599 1047942401966845312 4387275996025360983 15660824684464755144 555578269732584256 6268486673464585706 5820415554268417957 14911247542271888658 2193720391462082707 14222888735522171255 12798693104905948589 18274362373160034417 3229639466106939316 10762804638578572404 4631271361243946195 14574611495292772996 6819053077335149256 17883329453253377846 17228978131967492907 14616687765893206946 12972226296900191275 14784871372389489500 4689791157575812951 8113468659485909623 15434561161232334377 15332930442064027098 288147689552220234 9746117414987671645 5009180000280646394 3656330536349550108 14901186151064531003 2740740218121691201 13445105734587021706 8718688957580661754 5193892321013082268 12760567236358380259 4663664538552435278 15453523139103962741 13239102113835781191 17239385763522655790 3536610796785223428 7898605640324067150 8304745967363805108 17177767211553423435 11837106268954082537 6349503126490499515 1673104722710761096 6169382457471457107 10116863185927483080 14251072033897998069 3424681774928228849 12209729082888770638 2634085152468127888 6803182668074614376 1897035753170370351 5886103067015075373 4066022738615520615 16383800499598332183 4228278135707631127 6994554220304244281 11832859623331779260 2601656404171909193 13988533300375017401 14656393346891241710 1639760408198927115 11219465193406369927 13049410393113050619 491971229924367393 4585017206993346209 16578171970110956055 16124817599199951753 10701526326877792304 2526663392750937376 11110925696482008475 16201857950887771645 1186852034530197240 10774601347444059420 16137922533985272555 1649927662231689817 13482255955978785087 4695540940075551802 1390029300689923487 14130608956010159126 15567503060057152483 813933732385740895 2009532349997792113 3035603813723811673 548809569648334214 16643001302284878025 2400659182662048699 14520582170093867473 7300892352776753656 14737308987646160646 4691296618905212685 10706792242496043997 12847193191843352188 3143220955492159854 17394267463433025772 7205862132101971524 12981795136413445871 9994297397384097751 10267579867008987270 4609418796972978520 10686841219188889535 3584842694592197513 7434877281846325574 9947480929461783891 4824470794039158420 16239188676495577004 4363771059296303160 9616352770058193154 13279009798875178885 1342577161585459538 8566174919992232162 9678903171565711817 1651727695993788831 5579579728714270181 18145250015903607756 13627451622112403736 17247553515759005141 9971492482253285754 689668002874881123 3330049523839877504 9659249967888959785 17248890698819225682 9753827646678089024 16705646380348784547 6315788767845268057 14271599023193136179 979442204725272770 4862606593907120718 559751966771023805 3956135502782788581 12948470735251632779 16950604686803456298 10537799340049932865 13463157146689540986 5874572552122886993 11414448947158694968 5322182015175184834 18095700386975100929 7177493042386335879 13801429220031200078 17349972533948825022 12180799986580106260 2649331323138844031 10237248786401770261 5849765840108760050 1671110862732524424 2544940840305660230 9115432214075454037 49292413731679365 3262300139930522917 14415613926727699627 9366150683448513897 4803008570527320200 3082174791880058665 10748250254346390488 5785894686332231218 16872018159485150344 10612953487521084821 5782882505192810493 2826637029812439982 4845157065141020432 12012183055639499581 6135657133255501075 10016695474345765522 3362000480422402553 13393875260723855650 1757256143568181689 3150334242984745175 15247262439364580303 193324655215025060 3707177964743171716 5982726852798311355 11534046353916219774 1824607846094156398 13232478458431772468 15151747245643294249 6763461339384906311 9098367003011399017 1201768599065589086 16609241419762319011 3329328065596969777 4401432240240594214 219933676780818600 2436264169395850914 2981063688826242084 10526754631991105666 4698100647009447074 8675373718510251543 15276953980115703034 13644769773196376660 6683864622215491311 4363204587749229592 675335362230453929 10601499820836592934 16962841521518465727 8145432494744486362 96393773413077797 10066185300504134385 2124818451028049579 219
next_genome_id: 10100
next_species_id: 145
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 6, 21], [10, 7, 23], [11, 6, 25], [12, 5, 27], [13, 7, 29]]
  splits: [[0, 7, 13], [2, 5, 12], [2, 7, 10], [3, 6, 9], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0262216498924848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2219038928508232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5187579425868023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9352346670365681, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08377849995890396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6185069907063638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7660990698673893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556861514309828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3504354986923113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04299646833450854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48702158372240384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11101828034864053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4172404699384792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5517562300172687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9749732843199319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.636077952629282, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8966176988748547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5065960361114563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6426083240584064, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.83046479761032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.131100300273361, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6145713380519466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2613588440006565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4083288469144355, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28704796891151063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2926663687215894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0412900524752442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8643673327554529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8159211175249204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7464394488144099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3004032219785477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29329536585486815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.631027469686395, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0262216498924848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5187579425868023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9352346670365681, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08377849995890396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.784587298179488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7660990698673893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0560636123527871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.265874875452366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1611974339438702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11101828034864053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6844772536365507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3600688121505888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4234285583300232, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35296750101204566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.267502587058398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0232256517226774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4062090249302631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2836419247773465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6639642776332388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12019422162877358, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04299646833450854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4469865671454594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48702158372240384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32134961315068056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0898795504873344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.655977146540292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.545315372327483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.282405670740447, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1497317459405196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5065960361114563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.784587298179488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39876611990120825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5835448369475391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6145713380519466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6844772536365507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.631027469686395, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26512822532069835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.775849675168243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45303057031023736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5065960361114563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5357683052776068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2836419247773465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6639642776332388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12019422162877358, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42133458423148223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4469865671454594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.623168264967485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5538186015476071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0898795504873344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5517562300172687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.282405670740447, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05511879551848947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6639642776332388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4011467831143332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4469865671454594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0725960243941877, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9240552572954577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30096669894530825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5517562300172687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.602381268098592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9241928035952955, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8289122589192912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28843772357632846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5187579425868023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5065960361114563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08377849995890396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44809933317029205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556861514309828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6188136686889834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11101828034864053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4172404699384792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8080774368939334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9749732843199319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.947868272833495, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.459262939758344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3947602479320056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2290237130556647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2836419247773465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4469865671454594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6145713380519466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0898795504873344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5517562300172687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6340908144775457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.988516566886757, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6964476318362631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5025008961006017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.765361522253332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5357683052776068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1814044885062116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6639642776332388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12019422162877358, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6305852330580425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4469865671454594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5029272310536219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0898795504873344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5517562300172687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.545315372327483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8238999985287339, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.292081577429876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.579401042506493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3978177678651562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.355649442313419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5656807706995982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3591651328446734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7814156467423221, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4430045729470566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6233917310686508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0475983807203073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1468046308800561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0096605991207757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2613588440006565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.602381268098592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7495042504428138, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.594979727170017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4085565910988067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1304548843183135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.751712827553174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4921243093574994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1481011157574823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.83046479761032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1468046308800561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847463538226402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.602381268098592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4083288469144355, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33164033070741883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6842434750266629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0716920284972784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.572316842605403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5177897515690764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28690596995022066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.996404326266942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24959552755330217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0540883456795607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.285098194542922, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07074285650380063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2841868963094876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1547182901615527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3338979948390417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06431460041779784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.387394362834073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2067878993633126, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8625142126798522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18340928866023976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7125677394934682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33164033070741883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4001813592827346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.05597786787775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.377061496869331, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0483913448938036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5177897515690764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6026721878935115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3526459933288979, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1005166182060515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7280517978585657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5024499125404189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5177897515690764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.608103400981748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.447694407625158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3755423219655465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6189527181136605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.156443137343558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.118998242707413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29978057423774296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35103617644297763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8762196027116395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33164033070741883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.777083749985918, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5481323645981826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19745808668511153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5182364105750104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8992529198082514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5848170797650558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7977642499269804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.294593830260898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2610921789277705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4532825005435075, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5160758414241187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4965713695192697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5812714046856766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5390265611351692, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5177897515690764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08810417464345166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5977758034580503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.421511921252187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33164033070741883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1608201010020598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4663031709971789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5006218873045878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4016354805183634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33164033070741883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.58890650159882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.414630926729086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2452486521503814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.819667374492653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2607891999326917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2964788788673616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6904321951970813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05037908068195185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6103441279906885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11174183051797226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9162024447989956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3545112168469481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33164033070741883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1834001068802418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6629374527651446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2942628112663579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5798023399643695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23163157762708053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5177897515690764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17596734546751414, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.685736315406978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03918301515792022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5177897515690764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1197626879063615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.499258663136914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8877646406455777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8687659372753012, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.15560996644259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4008383997606706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5177897515690764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3834981969629842, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3232157102152011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.036968619023727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.640067043438293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7490249197777128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.607270595147327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.546901018439532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.940475808871316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23508751237260345, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8777302046203657, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7867374475331004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5295136803523899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.024098635578914118, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.62743161874224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0806940672290375, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6190636205050559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.019390323339925852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0600690561518846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1302100629414347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15604419793821744, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9352111768387835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6663360342853983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8667458390157292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0671913598795255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9868722755126633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8339095756920092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6163158595267809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8984773493235685, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5177986235837754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8832407179352983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2635771929658648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.4315726251178456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4744810398260497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7937508426577304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4395496207521843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.62501659819869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9833434959450851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06571686299553514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3743574846218687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2882458111887987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9305974240277832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0009889839453892, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9068466847170886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.62444220162308, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170504002144397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3381995116295769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03786058190675535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.679558636597251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45985068429364806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3757737657205267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2194414637441341, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9169017008280111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6031850937795606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6052910404941376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2130749841207416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9075046438693815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26856324177173, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8407870378695227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.027199956644594, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9449131093505322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8069869976354558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9287685887107681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.069072636609599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.763394878797388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2361117639229633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22504965159333468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.022119507126681037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03482519284375196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5602350499869055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8382955866445058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.586318827330219, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0048181838176036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2167695379642973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04715373195713965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08625080176187269, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.716119382602996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7560616992467177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7488090739097206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.442724102724858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39089987047133384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08411995918854742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7168164286559935, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2976320988226362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1701925671149611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3764652041770646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0848922116056348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5058821094851238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2959148350123775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.084481286513188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1774422555887605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8076329772865499, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3806290875462546, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4635400480690397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5741251688047098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4115223173858098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7120435143285146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25144864238480685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836019257651699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8600576215648653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3546421793224948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8788657237945665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.042824910004621186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9617963602862389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2183016673372109, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4530126844169504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7421035803750431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0879499024971477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6900701561752536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14858829545567065, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09211327721981677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.722357368050537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5292249724288223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2918069062324708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.939007815388781, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.522728619153858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6854114794843014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1854878528370667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.354336995709473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6081903287173953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8577823585481874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.583755976550754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5982187220665423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4674650773979867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.649847901065396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.488344760327659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0928258981432037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5066198294300504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8820483388291751, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2353928621601846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7442498137783279, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.447531080711941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9998537245174175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11438619420101326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1680189685731301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.357093639031522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3993484425046128, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3941336863985594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5271612232749465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27267661075348737, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2749799030624453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3582988931085759, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4050375804449309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.72118225324734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7627728465611306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.628645378752621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.346015447807913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.045334740978839, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44934306319687867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4491319666238858, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.015346009378133053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.460145607710958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6686607470219359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3218718230588287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.479013008754222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10391102525881157, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5797698642805447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0109203620617797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9528277553879677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9160436456002887, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.722026823087168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6507263923375117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8498742678962583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0032731471262197886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5653844135781909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6720675072039777, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6397921521506682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.149573822777482, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5966919590601555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7049629100056128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.969525539110465, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3394713480293024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39830826839053746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1462317603924315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5954924133097874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5299173656242427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8667162163476752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.006554523532940337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5945682503132321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.167879915023426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.947058507126061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0264238732441795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5936904599450537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8329183317518114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7186843840752276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09760132405830901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44623096917171856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7834058142942149, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05675356737389797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9545600690281236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.170733308632455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9878576763420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1283864692475598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2445819228216517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.020831474144643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7178268438661117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.594665424954419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.679173422949375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33242446761598554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07404492266512872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1135610882640452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2498407525732895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3029111263024897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1145350116521713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0668652641501164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.725595938775848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0598299546733503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.26901060186499, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6204564466744104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5003520898225986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.415511831987156, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2658848334704999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.915017544241263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.165447956443256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.528752961055533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9251669926577568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9718321467066564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014745168939580208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8345253251380915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4004885417297479, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.017822322229612747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7897677778571508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.77551583433945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4688452264120666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9587034006981274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15636884964960032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8549991578351428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9935736791058554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1093253632012331, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41920463928842217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0630467868034352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.182022841375087, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8904348429254323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.042883784285604576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1616691432070288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.915270999235856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5289702823015393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5494511279808876, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34576217084660427, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3154829311168229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.111800428727357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7686075486777435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47840744313081274, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8947407204235935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.749278514623475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1968808027343259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0551079190863044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1955444629739413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24144486831719503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7659923380460965, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4380788266236793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.118466514223683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6077006145766944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18422546231686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9727489951241322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8486683151670011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.772002225200376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30266753462454965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8948852187067862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0650325984155684, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7841412514377878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23007801130758498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.401249609727999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.216054879912244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4051659903837408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8842672117872397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0853446310885302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0004060306410365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6763575560243996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26347488619225284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.966682912249265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18629035479913114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3768554004740558, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0403412092262214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.01517743487818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.437038484543741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8514546380615169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6590455379149087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4685126908609619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1122373239498726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3367588376891777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7120942552538223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9932345615241234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8283375327455292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2392777463321554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03619556781065545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1041693029236836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3283830577503495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0465843107815864, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.01517743487818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8514546380615169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.28297464247584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3748828987924134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5763308368513491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1122373239498726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3367588376891777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7120942552538223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.338226097490318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8283375327455292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4627149796539003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9007847645353406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07543574155910979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2088159774436827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.02612590529241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3283830577503495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0465843107815864, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.01517743487818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.00850220742697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.114434964271372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42944754377149846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1019751537910254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7246874874831493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3367588376891777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7120942552538223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.338226097490318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8283375327455292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4627149796539003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5846141876193636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08437225342144006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7798661529606217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3283830577503495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2448967347858573, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.01517743487818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8514546380615169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6092700962501272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42944754377149846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5763308368513491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1122373239498726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5660945248795793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0403335094916368, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.338226097490318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8283375327455292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5912138782060483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10246082624080441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07452876428417543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2063968464577937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3283830577503495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8845297015560414, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.01517743487818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2242007815607856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8514546380615169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42944754377149846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5763308368513491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1122373239498726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0145722706295224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6069144639548008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.338226097490318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8283375327455292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4627149796539003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03619556781065545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1041693029236836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3283830577503495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0465843107815864, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0013596099473023142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9709172650856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6368876054500903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9922093474601312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42085166522418715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7605037771386467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2882634418259433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2909982831958575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6870113454838581, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4497698275286254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4098932297532416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8703250227613297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0597314126714408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9860496565629779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8267828230442134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5361054326925063, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4497698275286254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2292895193056692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3247001337104114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9468857590014127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3395104398378634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1508416525046998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8267828230442134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010941471637623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5361054326925063, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4497698275286254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6784203604504604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0760943038670665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4703451004013295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29770537024689503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5781415893271302, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9860496565629779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8267828230442134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5832113322061074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3716839891044693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5361054326925063, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0013596099473023142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5190414813588207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9709172650856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6368876054500903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4572724178543852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2006318777051423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9922093474601312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42085166522418715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6997124721691457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7605037771386467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47463128096873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2909982831958575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6870113454838581, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8996458182379627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2155892114261964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8119532090725123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062171192294914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09990160641153656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5134919953684967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6762514677466778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9293086806585094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2179230610742418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6908467161379723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4911153991695687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1570761175176318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6237289015323821, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1927902766702576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5361054326925063, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11041527557181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7763142449356493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9709172650856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6511868682972812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.482033892501605, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6260143901435976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.383849981185341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1570761175176318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8323410218050555, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6870113454838581, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8187881337634507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7406111179792957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15819067350527982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.016061442621855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13303873198893967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9191472826566454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3874419891903376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7341013986729708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25337234012002274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9023156368066179, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8675537165731062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.683220417544675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.658749111537414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0179478487771076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0809617478396203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.106269473305242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.258492524533003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3173856452866137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6352103569908345, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6944626484039982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9485614960151978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9709265637400422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9578006147591117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6153564069815385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41067757277140593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6162091953186394, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6944626484039982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8742930493133811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9757092247814076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20182356900903767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6162091953186394, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6944626484039982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9709265637400422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6855895123590625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3543652192531341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12463222137588237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12720311780978205, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6944626484039982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7815086100496587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0334552743789795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05487970610529669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9110397968527162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6162091953186394, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.689930690185736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9709265637400422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2959132320012273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5639925776415629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6162091953186394, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6944626484039982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8658452645926278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.917365944559081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3290457956340993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8953874469919925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6162091953186394, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6944626484039982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9709265637400422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8112662366450587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5266224141286158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5622974223213888, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24616102812393398, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6944626484039982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6802841777188227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9709265637400422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.792210768923187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6162091953186394, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 0
    created: 0
    members: [10000, 10001, 10002, 10003, 10005, 10006, 10007, 10008, 10009, 10011, 10012, 10078, 10079, 10080, 10081, 10082]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0368141231825359, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.525267556656663, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.022599626575141415, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.38430847069722374, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.49833152672689, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 84
    created: 83
    members: [10083, 10084, 10085, 10086, 10088, 10089]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.699191308450362, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.870681170597386, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.399026619786894, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 127
    best_fitness: 10
    last_improved: 91
    created: 91
    members: [10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032]
    representative:
      id: 9924
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07662893125350141, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0995354613603976, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4918581029585802, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.17711766993584616, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5671421507396717, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3204437207504064, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.24505505636378175, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.477432028918013, enabled: true}
  - id: 136
    best_fitness: 10
    last_improved: 96
    created: 96
    members: [10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10087]
    representative:
      id: 9934
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.946910588118019, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3957530039285269, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.54522920502477, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2101711341341117, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8634760589627775, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.428478827745744, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 141
    best_fitness: 3.586415949839604
    last_improved: 99
    created: 99
    members: [10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.1057421725944048, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8290134908211154, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.097346812815763, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2044662199985639, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3750136390731627, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.939956363506963, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8291768232253327, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.18141941776207718, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.666240213234894, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.474498827030877, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.11323148879675228, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.098133268096541, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6988502884574369, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7185945747062628, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.207613051571555, enabled: true}
  - id: 144
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10004, 10010]
    representative:
      id: 10004
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.35296750101204566, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.267502587058398, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0232256517226774, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4062090249302631, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2836419247773465, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6639642776332388, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.12019422162877358, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.04299646833450854, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.4469865671454594, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.48702158372240384, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.32134961315068056, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.0898795504873344, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.655977146540292, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.545315372327483, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.282405670740447, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.10050888116446305, 0.9949479510276236, 0, 77, 4, 6, 20, 0]
  - [1, 10, 0.10902635145537161, 0.9952324572320524, 0, 100, 2, 6, 20, 0]
  - [2, 9.94385301612827, 0.2906170678753554, 1.2682491167380676, 0, 281, 2, 6, 20, 0]
  - [3, 9.94385301612827, 0.2946690473121559, 1.3522016463114743, 0, 346, 1, 6, 20, 0]
  - [4, 9.94385301612827, 0.19425697167652925, 1.1085535722573525, 0, 400, 1, 6, 20, 0]
  - [5, 9.94385301612827, 0.3161702689620448, 1.45754817193655, 0, 500, 1, 6, 20, 0]
  - [6, 9.94385301612827, 0.2380841497195727, 1.1593320128911149, 0, 600, 3, 6, 20.01, 0.01]
  - [7, 9.94385301612827, 0.3075864996594696, 1.2633781061964546, 0, 700, 4, 6, 20, 0]
  - [8, 9.9836888243723, 0.3379791194012147, 1.603073937632761, 0, 898, 2, 6, 20, 0]
  - [9, 10, 0.3124743791093185, 1.4718447288770724, 0, 968, 4, 6, 20, 0]
  - [10, 10, 0.24900854313711054, 1.0954070199656458, 0, 1000, 2, 6, 20, 0]
  - [11, 10, 0.24086726281860837, 1.1353466425402596, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 0.6816328883608176, 2.012454827761687, 0, 1212, 6, 6, 20, 0]
  - [13, 10, 0.6238500090691026, 1.854135173902169, 0, 1300, 4, 6, 20, 0]
  - [14, 10, 0.8158335637811335, 2.178283652411659, 0, 1400, 4, 6, 20, 0]
  - [15, 10, 1.3034415375054704, 2.9439870306120337, 0, 1554, 4, 6, 20, 0]
  - [16, 10, 0.7575321864423767, 2.2084944498663592, 0, 1600, 3, 6, 20, 0]
  - [17, 10, 0.6721289875456082, 1.8228576635668154, 0, 1700, 2, 6, 20, 0]
  - [18, 10, 1.0436400467557523, 2.7053300477439555, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 1.3710810036647132, 3.1270035114177377, 0, 1900, 2, 6, 20, 0]
  - [20, 10, 0.9654208197383602, 2.5343179694379336, 0, 2000, 2, 6, 20, 0]
  - [21, 10, 0.8015286357594169, 2.3921017154695257, 0, 2100, 1, 6, 20, 0]
  - [22, 10, 0.8462183261153321, 2.1991045698619556, 0, 2200, 2, 6, 20, 0]
  - [23, 10, 0.9259641913760277, 1.9963342663295216, 0, 2300, 2, 6, 20, 0]
  - [24, 10, 0.7655005325889982, 2.215536490587567, 0, 2400, 2, 6, 20, 0]
  - [25, 10, 0.8327643965790728, 2.083565776869592, 0, 2500, 2, 6, 20, 0]
  - [26, 10, 0.8947088154146229, 2.203669135460998, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 0.7524133533253787, 1.898503902178726, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.595022271278219, 2.847838576722244, 0, 2800, 3, 6, 20, 0]
  - [29, 10, 0.7199371013102831, 1.8420727306722269, 0, 2900, 3, 6, 20, 0]
  - [30, 10, 0.6578760495650273, 1.5982809515555307, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 1.119796224529487, 2.316314088271133, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.4095387232399714, 2.6716983414474447, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 0.7236395518741962, 2.104143258129695, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 0.652633433671403, 1.899523495384444, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 0.48615090794268845, 1.442631643631366, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 0.8501264044238457, 1.545709616279556, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.9752927502213272, 2.0851338729373503, 0, 3700, 4, 6, 20, 0]
  - [38, 10, 1.1900295140277628, 2.5268878422063974, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.3142947254196256, 2.5867129743356103, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 1.4982434410167722, 2.8798904853728526, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 1.2098517632809338, 2.6670803717360285, 0, 4115, 8, 6, 20, 0]
  - [42, 10, 1.3748545932806082, 2.750596154523817, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 1.5193095809842005, 3.120350289857845, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 1.2135609898903743, 2.6415597975273384, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 1.12455391697276, 2.5883106579454176, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.231570485238675, 2.7799685386335096, 0, 4600, 8, 6, 20.01, 0.01]
  - [47, 10, 1.6955602929806721, 2.865007661807682, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.350453186734168, 2.82235330826014, 0, 4800, 7, 6, 20.01, 0.01]
  - [49, 10, 1.805727474659339, 3.2148678918252576, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 2.0263872764997384, 3.2994240638493078, 0, 5000, 4, 6, 20, 0]
  - [51, 10, 1.3164118510866498, 2.872040338854458, 0, 5100, 4, 6, 20, 0]
  - [52, 10, 1.9368996521188566, 3.1882045338230314, 0, 5200, 4, 6, 20, 0]
  - [53, 10, 2.0778612297342467, 3.308505243623118, 0, 5300, 4, 6, 20, 0]
  - [54, 10, 2.4388565567907987, 3.501321844666863, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 1.7501018986192143, 3.123209123394187, 0, 5500, 4, 6, 20, 0]
  - [56, 10, 1.4357884447284346, 2.7062792806401594, 0, 5600, 5, 6, 20, 0]
  - [57, 10, 2.1254972375237084, 3.442289116308367, 0, 5700, 6, 6, 20.01, 0.01]
  - [58, 10, 1.5999728567429992, 3.05032691573865, 0, 5800, 6, 6, 19.96, 0.02]
  - [59, 10, 1.7417108436767839, 3.314757398312877, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 2.218588881297339, 3.410987006288274, 0, 6000, 5, 6, 20, 0]
  - [61, 10, 2.56304151607816, 3.734472054280516, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 2.521122859710438, 3.8196490798357514, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.8617282007413913, 3.5041047420849543, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 2.517900893129261, 3.807966844391906, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 2.64913060051581, 3.8214163765838722, 0, 6500, 5, 6, 20, 0]
  - [66, 10, 2.0513067117596835, 3.432964322277514, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 2.519610753428444, 3.644342994546498, 0, 6700, 3, 6, 20, 0]
  - [68, 10, 1.6847009514379556, 3.1172111392488184, 0, 6800, 4, 6, 20, 0]
  - [69, 10, 2.289926920901186, 3.4751270287848413, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 1.6887737942527972, 3.2560990027928027, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.6505920772237863, 3.147514234204969, 0, 7100, 6, 6, 20, 0]
  - [72, 10, 0.8865003547543373, 2.2195602347599688, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 1.4918342405993663, 2.981956007838924, 0, 7300, 6, 6, 20, 0]
  - [74, 10, 2.4159928650709146, 3.360583393527135, 0, 7400, 5, 6, 20, 0]
  - [75, 10, 1.9325283637258064, 3.3780071225796386, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.026599685913936, 3.3263443495465927, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.0242222998776924, 3.3056623030530417, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 2.355278983743066, 3.504507188778337, 0, 7800, 6, 6, 20, 0]
  - [79, 10, 1.904739836538904, 3.4036777447820437, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.9995846489387057, 3.698311874805748, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 1.908391805646489, 3.29029556973491, 0, 8100, 5, 6, 20.01, 0.01]
  - [82, 10, 1.6804930599861065, 2.9129092024050554, 0, 8200, 5, 6, 20, 0]
  - [83, 10, 2.243994849330189, 3.318329842812397, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 2.1705251034541626, 3.4792807499405747, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 2.3390292542238043, 3.613101484772767, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 2.037544529525975, 3.3900546672941028, 0, 8600, 4, 6, 20, 0]
  - [87, 10, 2.103024893655863, 3.3817037152127427, 0, 8700, 4, 6, 20, 0]
  - [88, 10, 2.407546301636011, 3.7712344282184342, 0, 8800, 3, 6, 20, 0]
  - [89, 10, 2.572251301655177, 3.8113122832766266, 0, 8900, 4, 6, 20, 0]
  - [90, 10, 2.822791487778967, 3.914329290417102, 0, 9000, 4, 6, 20, 0]
  - [91, 10, 2.085606822601045, 3.46753022449294, 0, 9100, 4, 6, 20, 0]
  - [92, 10, 2.255542865812698, 3.552720814715947, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 2.378690007395782, 3.7316320870357966, 0, 9300, 5, 6, 20.01, 0.01]
  - [94, 10, 2.41578038226612, 3.6221382383646197, 0, 9400, 8, 6, 20, 0]
  - [95, 10, 2.320641364916114, 3.2840776157815577, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 1.328989144082121, 3.032283385368123, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 2.6554634711084693, 3.629221545665465, 0, 9700, 6, 6, 20, 0]
  - [98, 10, 2.0371268860538705, 3.4823117898088416, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 1.6347362745577354, 3.2754045833556504, 0, 9900, 9, 6, 20, 0]
# checksum fnv1a64 e785eacc7d5ef855
