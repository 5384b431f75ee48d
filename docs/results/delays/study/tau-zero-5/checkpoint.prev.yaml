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

rng: 18279316457351972512 10405480174619340413 9325893350001838095 10724382422960041803 1487770914025282178 3434365371864947109 5502408217382427013 7540801599178376796 3782058270671754828 568592147763248107 7906639320805851876 8810575773508206369 8147507457422325667 7056232391818171968 11463240134670678731 15743374985204484974 1302019601312712452 6322424014229978858 4693588840681780566 2026419641228336679 16832837611125248827 14829179665739642219 17183760957586961624 12829447161689171561 3329147630136234138 4617876730367695970 5873506164564989796 7252929736621622426 13776933261387360127 17092697511606998399 2096191352411636397 9872960484284130717 7004062596305367176 955953637472254643 6349383661336456056 529642731417450304 3168977822826666340 4032480076985948085 2493465112194788514 17304914175286606783 9772929995991322708 9191888846329462120 10520813132373739547 13636362732939519752 470309031245677976 13172394899782906787 12135344518453079564 18156851909709022801 11424623812872201460 13677508180305755755 7138362778264187958 7904771319430596639 4238526545996336140 15899622964152126057 1938742765211784518 17951382073195353004 8220821701687926029 17435846623777233918 483451907388428155 2049402907928621591 2559698545081689233 6121001521532922060 13679232346658860750 14630612440732621253 17549894005087154463 9978883188068458935 12765439022904488806 10003271182257039209 7508568635336397285 16914434944202251554 1311752597796214502 15963921172803781755 6938471300490631482 2562237816535362106 13933339691823111575 11208810834089506352 4768143785167079750 5707362211409845121 11460294306957002534 132715182239931167 16303578787419250778 11868085784103856535 16607590227517557473 13518807759059573999 11805836098588118842 3265978964548671750 8618651446496181954 5132198849025532788 9832575649341668018 3355651352297542335 9896938258285283465 2593950981146398027 6332744815662527677 17698005002645641551 2565973806747479150 5642407320445622970 2498523690451045953 17180646994828941914 5977021361668568678 3695617150988802738 15890613073713499433 8321419194737633498 3356272391199203129 2477184322750556346 4417346469167803392 11194606378888417750 4630260515186937367 3703338710846546797 1259512074128312937 9417503377482616012 10774497138061532424 12872458761938499808 8019689687169828773 3513426960765997572 1136192076346099849 1077231188037092764 9953238989968539555 10417252348443516809 16694275018129789866 9831662755936507732 12878866974045537330 1517036249013415336 270811340174940549 17094998652590748530 8863199294454489850 9969964100784818086 2168349270344422052 14283379621830368674 13165637807614832302 4340326297870130254 13552433850927954284 3001537625419510073 15519381419327526872 12228991344454098861 2660678395756038698 3794856139004376667 5192738747021687821 2536028370025090104 12506894164542777449 4842887336810996503 17994968844109570936 3302512797333848074 6675525636637148851 1225430784770363225 15941848410721320610 16265766230150703007 8320690593490410089 3680630425974795906 5333068170314752910 14419767147564985748 10263499951624769089 2481932961616617037 14951194267288923485 7799367974355277802 9212553139179052147 14362614232216511169 3347085198299354507 3300936544937859336 12215733227442073875 10636194886634147264 345338980917959016 16440311299725303268 9457485325514746257 2855433760764415576 3630859928033087354 8021289094537611827 16758074792371185596 13168292728232792002 3648584807790881730 8040577339138504319 3628005155652989051 1232900578041219587 18207152795527858981 13089573313098892715 18030386156286838802 17544018653500542820 14715348665712671936 9707251024740430359 592333275485215153 7682684382080431758 723610208215484112 1626150917768996939 5043710837548414323 11883812211399899030 14602504654171170180 14403029625794659042 5532891578924426882 3542163207033750856 1955566498507999255 12252501118313248583 16590451803444685773 2360957617485895096 1163394114925513173 2742407311961432868 9267462545185438966 9763874036776326554 16734167812147210776 4337663141956913371 641300089212852560 17194702909398857670 7005229686673261701 1837958884877785394 6328637849609023516 16109960011007776279 2787526578084512002 11839254711648341639 15220941087008774767 15526820674634748504 17565552386218401298 15900903337183746990 7219844489476311395 2138922846461947811 9227202512053527649 1532281576199188470 17577839091689620032 15159742294485757407 13151595900340205177 1465211229720277388 240063954748888799 9666254370816264681 16581537425820026301 615173787692351825 13839734853007033544 12946353672647870767 17955819137011728894 10004479031761819562 14189047593008023185 9055282325144927875 2437029585312673399 5891432561008351432 8475610240929339284 13974781113385016547 3093470692831804264 2082246909082244414 8437153083554868662 17333864247276656159 17568032335905875369 7298607445865904054 3368201199148133720 8782202404948384828 272520604514483943 14385060637432135770 15062507664508250340 18311970759219535711 12444944719338650486 14336624929840836971 4830625240416347236 15916637529309657836 12105471205157939194 8556359536832941317 6007652584594863143 17402983732856000800 11548643569730520543 16203065243796104905 10496122322234105524 13568254444798878089 7650805928867612376 9863956998935293428 3300414655790542753 12283206534054168937 3144445750546861488 18248315163445034182 7076923249343026853 18271861958428652142 7026225327702692586 17466947949040364451 16686686555911803226 9727590453634393258 13194864553887806160 8125123210805283425 9322309036314421921 16207369045449660880 1274584349815871147 9129011419786411326 9735160709033627983 7569854090329998216 1890163370855428038 2265300089924595618 11510415133390717844 6290091414151134661 12467726975031035826 2744182535775442206 10266621539693774611 16912346324703944282 16659661954752314546 5812193358493595976 4589316163801502693 3931745822755472373 11068132750393561812 10538661941007776898 5921070895471080155 6542129353285668351 8686545792492612264 2385735853667175521 3620118614580540425 1896345211070210492 7021781340934146524 1369519695388526998 13971379898446422403 9467682215354142278 8350209103242743171 17972344745732956669 4517030415993302546 994050698891736325 7585884093722927436 1516493060580849135 12289842300496846435 14418522240367905770 4683127811730264425 3021124363307790499 14550526434502547104 16915827068662014353 169
next_genome_id: 10000
next_species_id: 163
threshold: 6
innovations:
  next_node: 18
  next_innovation: 38
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 16, 34], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [2, 15, 32], [2, 17, 36], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 8, 21], [10, 8, 23], [11, 8, 25], [12, 7, 27], [13, 8, 29], [14, 7, 31], [15, 6, 33], [16, 7, 35], [17, 5, 37]]
  splits: [[0, 7, 14], [0, 8, 10], [1, 7, 16], [1, 8, 11], [2, 5, 17], [2, 6, 15], [2, 7, 12], [3, 8, 13], [4, 8, 9]]
genomes:
  - id: 9900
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.472184475070913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.649463350077967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.095326320287134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5426106063310133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7870432783739993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2440220250373826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7563744070114456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.713739615434669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34275197013994146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.013716107346590789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9767176077260635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9382834942424428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646602708718318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09946876802558957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2938628769071872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06821087523885691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8812947071656021, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9884656618808091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9562783893379769, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3358934567246803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.344651181308089, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7354080133032065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18254460031306358, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.131051577564201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31916737942719575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2901929686190547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.307814277697583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760427837434108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9196533110174003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5669195688320574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9376842340475191, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869165335455897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6831820213064699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4381025814150896, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40960880804056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09946876802558957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7567018250275473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33489843321060747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5324306982634721, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9278405781535369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7354080133032065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9906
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
      - {innovation: 0, source: 0, target: 5, weight: -0.38800413029728176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.313902304444448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36821373535120866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49217132395048746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7132708480700511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15415663196508744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8042196335347982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0733644352362994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1509258156874491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4658534898283079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2337769710815722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1291121787164694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7101446493462027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7380900483910857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4133013500307487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3177123704726647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.557952737124368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5534570974867323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.28449562571278, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8617552588998949, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4640081990924764, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.313902304444448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4031252792100568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09181391509604808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16270712859719522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5105518591442384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2615290541433544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7695399619511153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9001183347119022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4459422312844415, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.068167241249005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8544332058040458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.342585059764426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8185053007535099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8738052257772156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7740990274642182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6061590840864866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5858931233904294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.035632945142433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47381545587586194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.316987774012398, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18446718629259198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5921958929193396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8447590662140808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0081119530895706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0612423635527994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4646124275677228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3851961428611794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28103626399981996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7637852476451488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4997021627257985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0214933444316405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0766279966143615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.012723852435601035, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5168775165384805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08138875833135326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37441782810014423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22058264762959398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3282703004389145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7805407846805897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9602265196927897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3817228071054259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7794698895960552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3203715939268321, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9281793098411901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9334514661082196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12313019165456174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.083723324275041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0225820231267886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5849803802168154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.391047424827847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7092721378838607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04534452568130811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7467784282400756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6426836472400336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.045782173558542194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.769306837296936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7010741687741662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8230942722791881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4997021627257985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6866927011042141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1302041372107594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8987784571275933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08138875833135326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4591341862044669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3282703004389145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7303447956341134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3943588339521552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5694724314219636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5159415622676295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7166858997606989, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9334514661082196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25531612174985585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13512556477273074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7367421894765653, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5168775165384805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.204717253390963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08138875833135326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22991715951543235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17635324298114619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8389552863146676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05603756076969102, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2573772916262955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.996209341237154, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9334514661082196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13436576993639293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8469697629245552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5849803802168154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8522011077445143, enabled: true}
  - id: 9915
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5234085009236469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2056281500846362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7021808147459936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.524838901408365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3177123704726647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7493100909000916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5534570974867323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1660988565425416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0370694992918293, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2526610583640344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6024610759059215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6037945530139461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3282703004389145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4186294763483831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7965782673434387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4363606892998266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.690503329753563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1159653431730365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38169272065272963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8522011077445143, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38800413029728176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3701276089906735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4579696825797694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19422529765158378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16270712859719522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.584290030209701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7695399619511153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.507396050842474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.534042208942356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36857903524867586, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8544332058040458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2337769710815722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1291121787164694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02565420651568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5974871025700018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7380900483910857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7562604852416404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6710862807710702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2113642502777555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2562839164901631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8524855933686417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9423922394920378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.316987774012398, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4459170668733285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4432377212335576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0474667056819014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7247029316928691, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138928861220024e-05, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04342861109231824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.728817580252408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4579696825797694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9571752346616302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2679150834108877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8139212990434828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5984672601714001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0716434848464074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2615290541433544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7695399619511153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47262253615910627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5324137983638498, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5056258652490007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2946600941451833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4094346687713508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4619876878868363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24751930082068996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2850555714360563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3822239035294815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.939284077105964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6473939180720483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6681912652724864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7506186315931467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31148547213704647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6551347626035469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7016691360719787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3810768719441795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0333867702032995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.514433871506151, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1084326241244322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10901002041845631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3386437351600339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5234085009236469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7958290039027902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40724199099216196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7493100909000916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8581627544820507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2966646455461306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8911484252269987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7318507396282365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.107280936666121, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6604255465554021, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0628752459202856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.003491933651340595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1596185853443393, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3304518345511508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1509258156874491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12759586442854398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.180581989290397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2251551180045042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1291121787164694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6614978358156345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.644530671882408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03517588511797465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6575856609216177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4011126353203527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28374366588035804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9781646198996841, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8906242859236972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.330721759974999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7543269798397612, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1084326241244322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0945985091940962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4869699895435499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4890120026533968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9895265877236802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6037945530139461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6674549783217751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3074675613509906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7965782673434387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3834277463602311, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2097879601904893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4258414426566013, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8544332058040458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2337769710815722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1291121787164694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6856293888178673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7380900483910857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10239859197219131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7271073773579027, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1502646009728223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9583026004779287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31439461147997205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0193128514569518, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28349468154139024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.688255852163081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9868684882860062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21070044496970042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7965782673434387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4637656360397575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4651321323510498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0555398332774795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.23599179349144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48918505545326896, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4370900880788001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26314622890253025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4261965311445155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.841825302015856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0728472793125114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15179459875701964, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8346259511933374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7078171277086125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760427837434108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43544290561758386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13035566400523613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6684092733451164, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1509258156874491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25853351264699814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.425332525824316, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5168775165384805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.204717253390963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24750687346574338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6837640497716497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3282703004389145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8435394345815439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9368208343888396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760427837434108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8247889643725552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5159415622676295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7010715550299879, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2075076032807655, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1445104933231543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9784910116453366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1291121787164694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5271443550397337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7009340496078909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10239859197219131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6710862807710702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3134077191004745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1509258156874491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.316987774012398, enabled: true}
  - id: 9932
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5234085009236469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5632575036670717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31148547213704647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22766742681542662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3177123704726647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5534570974867323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.067310537963018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8706314259730676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3386437351600339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0370694992918293, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646602708718318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2659169580114163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07793579948423801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.283724940295261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7958290039027902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3177123704726647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5534570974867323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4781712511766107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2966646455461306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3754770571160212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0370694992918293, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7272948387268674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3145881115065513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5287398003789102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43405671613983354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6099543906157547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46911591370435723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.509484190660199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41466518358928117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1800093416272097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6421375357222323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9820609684642525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9620061500874886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1847708527783707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0486490739457621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5594487217519393, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8544332058040458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2337769710815722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06763220076612947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4561585782444247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7871528729604957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3702313128272774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7740990274642182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7380900483910857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10239859197219131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6710862807710702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5259835229785321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6758574729556464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5759944451252847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9983756188576941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4651321323510498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8617552588998949, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5352157566988939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.316987774012398, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.204717253390963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17412679586461757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6024610759059215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7805407846805897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.615943000816374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8389552863146676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1309136969440213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1366249261707846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3836170205621983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8197570498852749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8956051553191119, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505989613867745, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1783416026432056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5595784842976572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7815931627586874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9396775057309079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9399058172079948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5805043181850393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23481789416615534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8918976617351424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.739209465109621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22099969909344191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3701903974938071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5514638128741375, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4591341862044669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1744445863564195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0185058157376796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3943588339521552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5694724314219636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.400804526722883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.346827169925765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21541232629284157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9669924276755211, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.028021677281740043, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7367421894765653, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.746078893835912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.005716625525174379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5422910416047587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27442437583441753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.137263446292447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9196533110174003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5377208269916696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1125442347816203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41721257018502134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8848931135227117, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1479301125076744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5422910416047587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0151565472388544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0096479193913002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07741864228238787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.269991586415684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5399515285704399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7810721228919573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9196533110174003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2608208220641217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.235280925928682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.105575185738389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869165335455897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5997601905963308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08343336299444348, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2511328296750925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0591759598745671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7836525189230654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.236631463265768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37869747581360036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05386753001458444, enabled: true}
  - id: 9943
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
      - {innovation: 0, source: 0, target: 5, weight: 0.11451001805388644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7629159142532118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8716322180514336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8792396229764666, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7527708209000432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4669323708461488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1509258156874491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1783416026432056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.576983728448617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6473939180720483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8248382526790289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7506186315931467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3084730883855216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9852411422857077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6551347626035469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4261965311445155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3810768719441795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.898587513472909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8634159720887913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3701276089906735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0031878248058648806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4486360220618646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06875401750349276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6575856609216177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.584290030209701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8876963927809242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4027638389660324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.330721759974999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.646441976253369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9107846814768448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17604691843147488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9582233136725087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3017940602189015, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.272298735837513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26793456639233904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6426836472400336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6928423212567902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.957002432094263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3376100295598985, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4997021627257985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8603052956266485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8544332058040458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.629071860475693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40364748985094656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6027781258654239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.66546928828422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7380900483910857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10239859197219131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6710862807710702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0700865582749746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5385026906892483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.114870058964011, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29305912611594553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5352157566988939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2689562150189166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.488796929671693, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4523444058730581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3979043727712983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7958290039027902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3177123704726647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7493100909000916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5534570974867323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.415572885479296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.488700361020905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4954571033188843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3658676493486633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4591341862044669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7617199096343105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3943588339521552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3697045515342472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2338706024123758, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.686891409494332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4184015407170355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6530258939004399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7367421894765653, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4459089205909226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3448221112378405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5724192616646753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.17811186579766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8746447678238928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.006772016638413127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3701276089906735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6473939180720483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3866096704848956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4486360220618646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03517588511797465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6575856609216177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20545333605387314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7695399619511153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2700928864459522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7242469744435882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7779602520500664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.911103420167284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24737492110384363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7543269798397612, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.344651181308089, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10901002041845631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3386437351600339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2740560589066596, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22616885273650889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7319573223284399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6037945530139461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9435093645666894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760427837434108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6361664038583597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09972289464377826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6264240946021166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5168775165384805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15248708383917364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8800701958162112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9868684882860062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.367245930777846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8389552863146676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11510797757024177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2321808316428095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.009838256350641394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5182986497213492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8469697629245552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1752263067276074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8522011077445143, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7116052274615788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2337769710815722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1291121787164694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.035825470299837986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7004587925586168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9414283548910114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10239859197219131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6710862807710702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.557952737124368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0272925491138127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.892626287433979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8617552588998949, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25259279732987616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6657484961213966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.512585164947898, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.313902304444448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1105441548010955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2679150834108877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16998411277469655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7210600690406752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7894325174486654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.020847757147794382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5801950665682885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5332105100885873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7393448370932845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.272298735837513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.454091987907024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8543400827515435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6426836472400336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6928423212567902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6275566937371573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.898587513472909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7202381652773621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2703781518796702, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0599653609230661, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8233803079138066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1783416026432056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6793853160977497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2058622231921439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6579556592987894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9868684882860062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7202663866482475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1971449962511605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5324137983638498, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.898587513472909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4165098730800961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8634159720887913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1783416026432056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5595784842976572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7815931627586874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5201772052253935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7990174123885703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2183255200061943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2711986720028335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.898587513472909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9353834912848453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17432640685743628, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6037945530139461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3074675613509906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.936547792397982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4567937879756283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.040391807356444376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7815931627586874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0956611989046416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3037038034180729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12823311341355265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5946164504168702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9116940016646136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.898587513472909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.739209465109621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24180693731298786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3480281536648525, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2905351199882291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6736233378329258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21070044496970042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4545430175529446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9042616530613494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4651321323510498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.287404980092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.812993858838092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7779497842639322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.810139237072912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2608208220641217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0505772640703803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0222254574953356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869165335455897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45905706830919807, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24694936002058332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7617199096343105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7278689856317893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4844527823873823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3923098771061131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3362797282414007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6473939180720483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.002854120224526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7506186315931467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558615579880793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4785353479674825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6706656145074312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6362887070499395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10901002041845631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3386437351600339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6473939180720483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.002854120224526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7506186315931467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6928423212567902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.52003221945225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42443211676816606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36925740385505135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18281808100226837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.739209465109621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8390425521913802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5197530529365695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0737303105457068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38800413029728176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.313902304444448, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3550713172104296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4031252792100568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6087861448687792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16270712859719522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7485495448382238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2615290541433544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9493573931470722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.507396050842474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0044609848842472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0437405833398863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8873165306021078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4547923385282182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11900294153240143, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.204717253390963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2947105050069059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6024610759059215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3282703004389145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7595350112526991, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8971964022910355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3632569123218283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.015383413192056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35214701222705563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9877681721906452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8469697629245552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8522011077445143, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2333227093581292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5595784842976572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7815931627586874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5460478836056897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5805043181850393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32973345815765653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5324137983638498, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.898587513472909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8634159720887913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30502017252088093, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15469348469858257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.272298735837513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9364506532410443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5020993708988088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7805407846805897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21070044496970042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23481789416615534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4651321323510498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4591341862044669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6037945530139461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7617199096343105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22505307292532012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3074675613509906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5694724314219636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3452632148019807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7299118689960158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6115974153239604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2549643337167298, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14306078004824024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.204717253390963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8460944614244084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7815931627586874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8389552863146676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760427837434108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5324137983638498, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15955653474689047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0401049818208623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6612886895557317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8634159720887913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7950643837600022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5887426380085667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8522011077445143, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2337769710815722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.087871645057778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2857890701822943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5108498638626373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10239859197219131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9493573931470722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5259835229785321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6758574729556464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2897223030324179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0890033475585834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.777237573316514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.386559204974691, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.569829865243669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4155654196099794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4547923385282182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.316987774012398, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1783416026432056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.586415220844257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.724358404039016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7542973981786874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3312928530437635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7810721228919573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38101802969047055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9196533110174003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.105575185738389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0517393266642867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3068584597762053, enabled: true}
  - id: 9974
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
      - {innovation: 0, source: 0, target: 5, weight: 0.044441856427191284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35813058716995627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646602708718318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28289912338504586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4394188138245656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7354080133032065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5783686829749095, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6473939180720483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7190002243962447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7506186315931467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7805407846805897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006816179425970126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2911282448168857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.739209465109621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0588441730150462, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05479969716880795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2776677356559345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7855627946947343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.530246858965866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29645964909938693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3177123704726647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6306668627063844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9774644308482812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1509258156874491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08469367254824925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5952450613187965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3772277868669485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9868684882860062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.068774877126369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21070044496970042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03937349976628837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4559476069725825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8665972197091042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7876126906483406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.192772043314862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9002443734451866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13400626618917041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9626302163581653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3074675613509906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5444477497657816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09006125449237934, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41637837685054346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3358934567246803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7354080133032065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.733102162536786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2901929686190547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2189499517383493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39908958992818266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760427837434108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.095220592294606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8703677201878027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9211464270325973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7800165080587953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6856888876772085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.451513557430546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.389019397022754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20279380695652335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6515369019803225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47489017312161313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.806810741098117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1503285052898073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19176862556597546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23481789416615534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8977053242192641, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0001649263208625, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7226195078728628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1486278965223105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4651321323510498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1010566491083773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.23599179349144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4591341862044669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844755744849857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.82103227115169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3943588339521552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2480282130535103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7188273292565815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.400804526722883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.058010059264918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8677757482893511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8385847997325602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25531612174985585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7367421894765653, enabled: true}
  - id: 9982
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.485900584587196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5523630821706662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8084059746977158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7790387261372473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5234085009236469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5261697016696808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.799721239025859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3177123704726647, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.038322677475957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5534570974867323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2966646455461306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.355666886869841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0370694992918293, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.240266659452936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2098227455964292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.272298735837513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8447590662140808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0643195821608562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5434833556057163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6928423212567902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.957002432094263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562810337446744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4997021627257985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9271550981949053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37468722015397926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8603052956266485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9985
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49121321950387736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2947907286510216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7297020848373771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5538376758131822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5436200600941146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8541992573854031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6883472737108638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48189421684834777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22017754356273594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.002854120224526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7506186315931467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6060937412170766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7285260834835583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6877751744813124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3810768719441795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.545428566093418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1084326241244322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6183368630963743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3386437351600339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16870193628629568, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.646602708718318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2665277682590286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9163896610462046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2938628769071872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0238449099734002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.369544873610673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8302826380718056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9674572519266007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6029325869792095, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21828086590408433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8904321015853056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7474260030954027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3915005843728877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.455804548533903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760427837434108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4335370846281199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.509484190660199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.196022780775268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789442748765313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8079243588281992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36958886407646074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.584290030209701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7887589771055161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955848461676339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3962873402812956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.806091283392022, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46399230431448346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.020503429892012, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1783416026432056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2161066713191608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8682135165217865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27123603975086863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3436268173262176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5805043181850393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6551760007268286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.009991489800597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.898587513472909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4651321323510498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17014815740424027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.001162848141797, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5251571967691594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0031878248058648806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.766444991957051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40226373836653506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0946720361226636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367519427889271, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3975791838525586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33608182348020743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27462008239737123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.333989006698538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5595784842976572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.272298735837513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7815931627586874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.600536152733087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5120069324315915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6928423212567902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4261965311445155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5324137983638498, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4997021627257985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24831600563218542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6543955410285358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34009380945992596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5168775165384805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6448478375577175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5172657439255931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3706347240328287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3282703004389145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3797902196069853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4872621330191147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760427837434108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5159415622676295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.848198884440507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9334514661082196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.509484190660199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7909114757609028, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3701276089906735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6473939180720483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.002854120224526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04267228592064737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.187777445916975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5108498638626373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6551347626035469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2911282448168857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5259835229785321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2897223030324179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9342373948007083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.794430041945148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0252916933477263, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4547923385282182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11900294153240143, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4409141166301863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.427245991593101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.003423489400632196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8578707094298561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2901929686190547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4703127018127387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7810721228919573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3894788210785864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3975679875214722, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2771091218948184, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.460051987079245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648302233679458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.623353311186086, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08343336299444348, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8686479259399833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.187459840710264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5088858788958108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2309773579634617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3915253045277645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21070044496970042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7958290039027902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.014703101313833566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39695990062759007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5534570974867323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5722109393743804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2954107816806437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4651321323510498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8310133931852147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36957082478198644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0370694992918293, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1668542047313712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4735308293586777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.385894855893268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9958802606200816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9577934097380956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4803941840214874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.120426633836197, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3069100962829898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8873165306021078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3945114394814526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.509484190660199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6238936440374513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4081327900874048, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2785775847602062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3701276089906735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14364902067487387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1890003988089457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249347548639012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.500559020148453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8667799390526688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.133362890854471, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6851905010487758, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.15797677718895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9334514661082196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.119661773411846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8956051553191119, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2464326899727517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5849803802168154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8522011077445143, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15061554336466998, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1723711129241436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6465931951037138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16322778493476608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1334028006733408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11887897589243818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.785464850108255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1194493229576299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8390345010541418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04332359485088749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2616179138915846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15182329139484685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4236722575506342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.630928563783741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6601087417196302, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.509484190660199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8649432703162574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.490413156532749, enabled: true}
species:
  - id: 0
    best_fitness: 3.1838956731370116
    last_improved: 18
    created: 0
    members: [9900, 9901, 9902, 9904, 9905, 9906, 9908, 9909, 9910, 9915, 9916, 9917, 9919, 9920, 9921, 9922, 9925, 9927, 9928, 9929, 9932, 9934, 9935, 9940, 9941, 9942, 9944, 9946, 9950, 9951, 9952, 9955, 9956, 9957, 9959, 9962, 9963, 9964, 9965, 9966, 9970, 9972, 9974, 9975, 9976, 9978, 9979, 9980, 9982, 9983, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9994, 9995, 9997, 9998, 9999]
    representative:
      id: 9891
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.28063038295241977, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3701276089906735, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6103812570034197, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.22725455328969113, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2592265978418612, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9775483392140893, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2901929686190547, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7132708480700511, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8218241251810403, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9196533110174003, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.41231855579580384, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.9002237420866004, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1084326241244322, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6473825222219494, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7410425182785243, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4365430384985731, enabled: true}
  - id: 148
    best_fitness: 4.639205675667548e-46
    last_improved: 92
    created: 92
    members: [9903, 9907, 9912, 9913, 9918, 9923, 9924, 9926, 9931, 9933, 9938, 9943, 9947, 9948, 9949, 9954, 9960, 9968, 9973, 9981, 9984, 9992, 9996]
    representative:
      id: 9812
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.41203824946076906, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1637822735450198, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5422910416047587, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9741515024231415, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8277053424254697, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2961572104542144, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0573772473309861, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8949003858640744, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4364209385683331, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7958290039027902, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1550652261914742, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0772139145680608, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1731332895138937, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2960453842538726, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8389624437863439, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.105575185738389, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5768211887180223, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5409718924514151, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.08343336299444348, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9945]
    representative:
      id: 9811
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7241242668632837, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4556951917113228, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1291121787164694, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.8131652527155757, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.500830970061272, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4486360220618646, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6405247671836101, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6575856609216177, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.20545333605387314, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7695399619511153, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2700928864459522, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.230290984991958, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.43202889112145, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.1738772654329367, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7543269798397612, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.233228297252237, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9908888129523721, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.562360146003959, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.426438908277469, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9911, 9914, 9930, 9936, 9937, 9953, 9967, 9969, 9993]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5168775165384805, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2354126676764743, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.08138875833135326, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.37441782810014423, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.22058264762959398, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3282703004389145, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7805407846805897, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9602265196927897, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3817228071054259, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7794698895960552, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8995717810276063, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1897120444124405, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3203715939268321, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9281793098411901, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9334514661082196, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.12313019165456174, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.083723324275041, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0225820231267886, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5849803802168154, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 161
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9939, 9977]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7703246974374047, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6313608754783404, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4591341862044669, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1744445863564195, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0185058157376796, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5373976605051571, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3943588339521552, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5694724314219636, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.25990640251447056, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6312114263472572, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.400804526722883, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.346827169925765, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8771131565755405, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.21541232629284157, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9669924276755211, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.028021677281740043, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.015181471044192207, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7367421894765653, enabled: true}
  - id: 162
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9958, 9961, 9971]
    representative:
      id: 9958
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1783416026432056, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5595784842976572, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.32813720141989633, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7815931627586874, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5201772052253935, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.273568097177501, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.17516022989971, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7990174123885703, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2183255200061943, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.508938016399634, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2711986720028335, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.898587513472909, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4964684677986462, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6438619447541378, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4599589541156753, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9353834912848453, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5596732488440784, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.21561754031166, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.17432640685743628, enabled: true}
champion:
  fitness: 3.1838956731370116
  generation: 18
  genome:
    id: 1843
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
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
history:
  - [0, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 77, 4, 6, 20, 0]
  - [1, 1.7875020770774237e-47, 2.162424281837297e-49, 1.8135516390308005e-48, 0, 100, 5, 6, 20, 0]
  - [2, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940246e-48, 0, 200, 3, 6, 20, 0]
  - [3, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940246e-48, 0, 300, 7, 6, 20, 0]
  - [4, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 444, 8, 6, 20, 0]
  - [5, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 539, 12, 6, 20, 0]
  - [6, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 652, 12, 6, 20, 0]
  - [7, 1.7875020770774237e-47, 1.7875020770900042e-49, 1.7785421104939052e-48, 0, 718, 11, 6, 20, 0]
  - [8, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.778542110494025e-48, 0, 810, 7, 6, 20, 0]
  - [9, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.778542110494025e-48, 0, 915, 9, 6, 20, 0]
  - [10, 2.437182754478041e-28, 2.4371827545801446e-30, 2.4249662226375316e-29, 0, 1074, 9, 6, 20, 0]
  - [11, 1.8772107666275497e-27, 2.120929042075354e-29, 1.8810463737277926e-28, 0, 1114, 9, 6, 20, 0]
  - [12, 1.8772107666275497e-27, 1.8772107666275497e-29, 1.867801129595698e-28, 0, 1211, 10, 6, 20, 0]
  - [13, 1.8772107666275497e-27, 1.877210766627833e-29, 1.8678011295956935e-28, 0, 1330, 9, 6, 20, 0]
  - [14, 1.8772107666275497e-27, 1.877210766627833e-29, 1.8678011295956928e-28, 0, 1412, 9, 6, 20, 0]
  - [15, 1.8772107666275497e-27, 1.877215523925612e-29, 1.8678010817890464e-28, 0, 1511, 10, 6, 20, 0]
  - [16, 1.8304774118723695e-18, 1.8304774137495803e-20, 1.8213020287015762e-19, 0, 1625, 12, 6, 20, 0]
  - [17, 5.0599729327236984e-09, 5.0599729345541754e-11, 5.03460950014121e-10, 0, 1704, 10, 6, 20, 0]
  - [18, 3.1838956731370116, 0.03354604460290059, 0.3170772687351504, 0, 1843, 5, 6, 20.01, 0.01]
  - [19, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 1900, 1, 6, 20, 0]
  - [20, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2000, 4, 6, 20, 0]
  - [21, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2100, 1, 6, 20, 0]
  - [22, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2200, 6, 6, 20.01, 0.01]
  - [23, 3.1838956731370116, 0.031859338112446366, 0.3167916347925049, 0, 2300, 5, 6, 20, 0]
  - [24, 3.1838956731370116, 0.04846199208327218, 0.35588745739149685, 0, 2400, 3, 6, 20.01, 0.01]
  - [25, 3.1838956731370116, 0.03203831042299488, 0.31677975753309734, 0, 2500, 4, 6, 20, 0]
  - [26, 3.1838956731370116, 0.0318389567317363, 0.31679361958290864, 0, 2600, 3, 6, 20, 0]
  - [27, 3.1838956731370116, 0.03183895674560388, 0.3167936195815146, 0, 2700, 6, 6, 20, 0]
  - [28, 3.1838956731370116, 0.03183895678795771, 0.3167936195772571, 0, 2800, 5, 6, 20, 0]
  - [29, 3.1838956731370116, 0.03183895674279338, 0.3167936195817963, 0, 2900, 4, 6, 20, 0]
  - [30, 3.1838956731370116, 0.031838978038635043, 0.3167936174415561, 0, 3000, 5, 6, 20, 0]
  - [31, 3.1838956731370116, 0.03183918842313013, 0.3167935963054331, 0, 3100, 8, 6, 20, 0]
  - [32, 3.1838956731370116, 0.0318389567313711, 0.31679361958294555, 0, 3200, 10, 6, 20, 0]
  - [33, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3300, 4, 6, 20, 0]
  - [34, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3400, 4, 6, 20, 0]
  - [35, 3.1838956731370116, 0.03183895673137327, 0.3167936195829451, 0, 3500, 7, 6, 20, 0]
  - [36, 3.1838956731370116, 0.03213711324534421, 0.31677754380186685, 0, 3600, 9, 6, 20, 0]
  - [37, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3700, 4, 6, 20, 0]
  - [38, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3800, 8, 6, 20, 0]
  - [39, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3900, 6, 6, 20, 0]
  - [40, 3.1838956731370116, 0.03183897333751006, 0.3167936179140079, 0, 4000, 3, 6, 20, 0]
  - [41, 3.1838956731370116, 0.03183895673186749, 0.31679361958289626, 0, 4100, 6, 6, 20, 0]
  - [42, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4200, 4, 6, 20, 0]
  - [43, 3.1838956731370116, 0.03183911118032175, 0.3167936040639669, 0, 4300, 7, 6, 20, 0]
  - [44, 3.1838956731370116, 0.03183895673137017, 0.3167936195829458, 0, 4400, 5, 6, 20, 0]
  - [45, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4500, 6, 6, 20, 0]
  - [46, 3.1838956731370116, 0.031895344723625325, 0.3167884152103303, 0, 4600, 3, 6, 20.01, 0.01]
  - [47, 3.1838956731370116, 0.031838956731835164, 0.31679361958289715, 0, 4700, 7, 6, 20, 0]
  - [48, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4800, 5, 6, 20, 0]
  - [49, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4900, 6, 6, 20, 0]
  - [50, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5000, 6, 6, 20, 0]
  - [51, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5100, 6, 6, 20, 0]
  - [52, 3.1838956731370116, 0.03183938644961623, 0.3167935764234861, 0, 5200, 3, 6, 20, 0]
  - [53, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5300, 1, 6, 20, 0]
  - [54, 3.1838956731370116, 0.03183895673137307, 0.3167936195829451, 0, 5400, 1, 6, 20, 0]
  - [55, 3.1838956731370116, 0.031838956731370154, 0.3167936195829458, 0, 5500, 2, 6, 20, 0]
  - [56, 3.1838956731370116, 0.03898102310931661, 0.32396352124951994, 0, 5600, 2, 6, 20, 0]
  - [57, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5700, 3, 6, 20, 0]
  - [58, 3.1838956731370116, 0.03183895673138054, 0.3167936195829437, 0, 5800, 6, 6, 20, 0]
  - [59, 3.1838956731370116, 0.0318390821838818, 0.3167936069769527, 0, 5900, 5, 6, 20, 0]
  - [60, 3.1838956731370116, 0.031838956731370154, 0.3167936195829458, 0, 6000, 7, 6, 20, 0]
  - [61, 3.1838956731370116, 0.03329717874348213, 0.3169792668386869, 0, 6100, 3, 6, 20.01, 0.01]
  - [62, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 6200, 6, 6, 20, 0]
  - [63, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 6300, 8, 6, 20, 0]
  - [64, 3.1838956731370116, 0.03189897465023905, 0.31678815035529406, 0, 6400, 5, 6, 20, 0]
  - [65, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 6500, 7, 6, 20, 0]
  - [66, 3.1838956731370116, 0.03183898009249636, 0.3167936172351501, 0, 6600, 8, 6, 20, 0]
  - [67, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 6700, 8, 6, 20, 0]
  - [68, 3.1838956731370116, 0.031838956731673494, 0.31679361958291563, 0, 6800, 3, 6, 20, 0]
  - [69, 3.1838956731370116, 0.031838956731382484, 0.3167936195829433, 0, 6900, 1, 6, 20, 0]
  - [70, 3.1838956731370116, 0.031838956731378494, 0.3167936195829441, 0, 7000, 1, 6, 20, 0]
  - [71, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 7100, 5, 6, 20, 0]
  - [72, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 7200, 5, 6, 20, 0]
  - [73, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 7300, 4, 6, 20, 0]
  - [74, 3.1838956731370116, 0.03183895674260975, 0.3167936195818164, 0, 7400, 5, 6, 20, 0]
  - [75, 3.1838956731370116, 0.03183895674616812, 0.3167936195814572, 0, 7500, 2, 6, 20, 0]
  - [76, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 7600, 2, 6, 20, 0]
  - [77, 3.1838956731370116, 0.03183960272793668, 0.3167935547218959, 0, 7700, 6, 6, 20, 0]
  - [78, 3.1838956731370116, 0.03184143901316808, 0.3167933706945914, 0, 7800, 4, 6, 20.02, 0.02]
  - [79, 3.1838956731370116, 0.03262227392152147, 0.31681076749445364, 0, 7900, 5, 6, 20, 0]
  - [80, 3.1838956731370116, 0.03262227392146472, 0.3168107674944597, 0, 8000, 6, 6, 20, 0]
  - [81, 3.1838956731370116, 0.032931576277726714, 0.31678881766075967, 0, 8100, 6, 6, 20.01, 0.01]
  - [82, 3.1838956731370116, 0.03190808543137479, 0.3167873459295998, 0, 8200, 7, 6, 20, 0]
  - [83, 3.1838956731370116, 0.03183895673145373, 0.3167936195829374, 0, 8300, 7, 6, 20, 0]
  - [84, 3.1838956731370116, 0.039580787780090415, 0.32526738629732643, 0, 8400, 2, 6, 20, 0]
  - [85, 3.1838956731370116, 0.03455356435942404, 0.3176710022233891, 0, 8500, 5, 6, 20, 0]
  - [86, 3.1838956731370116, 0.03183895674560388, 0.3167936195815146, 0, 8600, 6, 6, 20, 0]
  - [87, 3.1838956731370116, 0.03698062289332792, 0.3203873018656168, 0, 8700, 4, 6, 20, 0]
  - [88, 3.1838956731370116, 0.06367791346274024, 0.4457453942391824, 0, 8800, 2, 6, 20, 0]
  - [89, 3.1838956731370116, 0.031838956742253496, 0.3167936195818516, 0, 8900, 2, 6, 20.01, 0.01]
  - [90, 3.1838956731370116, 0.03183895673178574, 0.31679361958290425, 0, 9000, 2, 6, 20, 0]
  - [91, 3.1838956731370116, 0.03183896951573205, 0.31679361829809394, 0, 9100, 1, 6, 20, 0]
  - [92, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 9200, 4, 6, 20, 0]
  - [93, 3.1838956731370116, 0.03183895673137013, 0.3167936195829458, 0, 9300, 3, 6, 20, 0]
  - [94, 3.1838956731370116, 0.031904581019488516, 0.31678769695001613, 0, 9400, 5, 6, 20, 0]
  - [95, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 9500, 5, 6, 20, 0]
  - [96, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 9600, 6, 6, 20, 0]
  - [97, 3.1838956731370116, 0.031838965984472264, 0.3167936186529862, 0, 9700, 5, 6, 20, 0]
  - [98, 3.1838956731370116, 0.06374353775085864, 0.4457364974939075, 0, 9800, 4, 6, 20, 0]
# checksum fnv1a64 32966379ced3461b
