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

rng: 3315729804080085018 7268441577006830930 14327048736699055887 15187127438483554553 4469504823132723302 16926824418384807073 9509172085847620315 10988231331455549991 5050513591404460814 17685310612594466515 792187345332803810 14158861437220046269 17838443435362637068 13416754018338679725 4909940611699594103 1137189446778351361 10862603729766383410 6258826989113602854 596460412891722598 14051514472725857743 11087986879989922961 12919866626733038414 15621549021664745148 10943715445181084780 3107600902628525821 315498616837827855 10192590444818597535 596689820192373228 1482145550579317402 8084953712369158116 13969121190628017784 2014628241654062249 9741376116518623192 16084654425565082018 9106471993862925447 13314733598094959862 2702717484722806728 10597066737938498269 5214773759463330888 6106278814481820095 7696841282623901041 7860779398583603754 17892898209848242605 1876558499148477303 12708719785233191205 5042057612344719901 15644902336719778529 7814752538374371177 13681380076329011512 16742191189575536914 4569639639282102042 2462287420707851665 7546175420114164107 10199752508347643653 3663887962656723783 6372576606352929332 1652557613991849319 8879531335929131947 9192785013008058073 15406431291493480546 2719294683458917309 17908454509232046839 12164202506214842651 7602886806828544796 18255111582244990128 8016452187296016798 628037269315426807 16570042722983227729 813661408183768315 18389050711309574997 17050979859313206490 12903254593275368281 18414241267137205017 13321241333361488565 17749145735155390461 9538976611902648793 10789181407229706185 15481537471534851401 13540681920786849665 2793799298944312086 825764338192488127 3950366248416081813 13269327680351280676 2095091108129551088 10540047886225739241 4840003161322281527 17947144331639097669 14914791545173234686 11705918585786912331 2434619389246742121 15416220604154959378 12727314158168020634 7777205591020026942 15989947838680533320 12187791799001002261 6735021359821024453 17832761269520127429 5796306163349408480 183001825390508085 4889504479954285609 118859260943898242 10668259955623476775 9640087349860615566 7562318035673238582 1629940603208290664 14673851685987415820 3175138575528079234 3177221281899934683 6464365058601516148 312150729115680297 13584507391530636732 262318323413602402 10094185252848926945 2211193185628566149 1667991410672152493 2429223245313748728 17437907910013715168 12741828167801533733 2210008487774992675 9058025186073140224 2118598960603240479 4847042909450955832 1841638720779594060 11390375679166360034 1378351575445332851 16357899470498322651 14336665880370758232 18034009762215065050 3784104160006774214 13668769108516049301 10756186767386820365 13907029184893836791 7916743563821025926 4216295129022848771 12655132481324984935 8360726434682787466 5831514748830661643 9325778642254686684 17755874303853542130 18042884209548172171 4820653379444122046 2788974476751555875 12187905723246879329 11528238843184326805 7110569969054278513 233379903153994157 10132252951476414304 8703951971216501426 9971534340802071153 3099290409955897235 16699307427967901737 17224001681645687494 2364214325328215406 3881337857498678572 15561456876800763103 11550968456122958275 12879921416980788088 12003389013728374802 7508856316120107106 3677186946570888565 11573135339263096647 16954014794811269486 454897287430251257 3494649232478341668 6054288267490086328 7433029485750977057 13964748903741406528 18248704075956009922 16442558137881594785 4103159868335734187 77229265253424127 10719073794738719786 14334081327240194196 8139036197235174986 3327721254629146083 16317727982865300416 7482471194701993712 9252559063596949561 17854091948781722792 7107027321606461583 17480171019666785952 12153244422397675004 12251750573555888049 6655049567235950161 15321536658942692467 1339625562270340560 11662214458809186776 248268861731623391 10038331504145312653 6726753634814462064 4657225778102208705 7190557915510256100 10479911267899201335 5832033670968420676 13085950230740742683 13377615081936412126 16556231710022046329 17350141436639644511 1669120208156255280 15666762780036541682 10882156204282735261 4742873164591729336 13778987207005679036 2341774268314663059 17260340965623191133 18391459350873350433 7812368487295912685 18109015721901883550 5631721663674788154 6247734181424879857 13915161136316816933 16183327954066939184 1801538490425983663 3538762022578040341 15581306763623920556 16101364942385152592 10112913053335152166 4378462095309838170 15144400362765831370 7402322193269753900 8872045395574329146 13762910369162492310 16050250256025893618 2418395088318493172 3719678511874761514 16358904419653502518 9454573719585884080 655596546225432058 5574440273364303372 121297196834745890 12216823589978066055 12267599742913260572 2462723636127180768 452526430816337549 1843579123398503237 11248386020908135984 14811266496219724967 9978682543799879689 9521591653164774269 14157038680768030870 11173796595972313492 8861956062254915417 17705777564064977886 9803467232861441473 2604561825126169850 16246411016817487271 850488304249582554 15238107888843120499 8983201159580108976 3893304710673938713 12838226066719435889 13188940375198008874 8160762921559974217 9885948779274043810 6130833990848127641 14699739295845677967 1849617944090621331 6328874026463570021 12157387558023039241 8538998601270276828 15430008427053748293 10642563918496698977 14790540769824609743 1405131571871411088 3654625488165210406 2642059968228956828 7911499750156926101 10852917178627416090 12064690907851387057 10131882631244378073 8813533140255257193 15390157417742633917 9856091005273351984 5563055626147829747 13051438404257869365 2478873343682584391 902126812462241979 9552788040345122594 17713531651691644865 14460489059474852781 3762105318797884883 17004296955781533472 12325442287154998906 10873239440853042291 3660406889449654582 10858345891507728473 5075690124642123516 3438895523079496075 7115917393797443372 12801229944309624101 1240030577629142697 8803293086659588361 17209930063355770279 1156170932414272887 2931922178380421685 8893611194233361951 12268902459913422014 1135699477550606896 2107127690076384959 17674436635559420003 292977713236544613 9672437247497159993 12619984801472285983 16890626056144339197 2946054274838162142 5635689518153620169 7625844392077429989 16209073714873497980 9931752098021618265 12843516254673743007 8258965524471774863 12657119881450012110 33
next_genome_id: 10000
next_species_id: 159
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 13, 28], [9, 6, 21], [10, 7, 23], [11, 8, 25], [12, 8, 27], [13, 7, 29]]
  splits: [[1, 6, 9], [3, 7, 10], [3, 8, 12], [4, 7, 13], [4, 8, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9939185330581853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243002056200105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5876172984493993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.282477546210859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6287682742187877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.743176037324612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4247750207952618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1558430256319274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0064139333810986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8453336173220776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3226406634758834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.563335063593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4880973728549168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6456246912381056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6138518839195782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.341095900033272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.504090307067074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5868879863687697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3877788398032742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3127924380592296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0910031107709945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9939185330581853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6287682742187877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4517946671854065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3877788398032742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1630592205728636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8140815926862143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4697752703688705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5430109281022992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1030212387584695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4695555671715468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.755015293975242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4521814840461184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.933565285844895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6296602557745374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7855829938272585, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.012814877457317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12788858080710802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9061405986476507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.327660225774873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7120620646580342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8143099791033326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3877788398032742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8453336173220776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.563335063593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4688197106415783, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3528117031738924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9730816562973337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3839088146996303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5480411345885778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8286754316365448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8499724308479388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1471194591639913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2254741157358252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4631988211295672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.530543180883842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6781763172386883, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3528117031738924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6668388413104634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.501100033404259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8144862510420223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.136364608908516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8499724308479388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0325642269774846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1471194591639913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25773220501169114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.530543180883842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7236866509644737, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6875746112794434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9890708732025209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3166802357572982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243002056200105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3877788398032742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9920446361666149, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.012814877457317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6287682742187877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7706059358704835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3877788398032742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5304930236720984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.452487092208212, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.563335063593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44835709201590435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.517184078574962, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3528117031738924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.521662054767384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7847436020433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6287682742187877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3156820499678323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.141159280257818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6748044443781753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3877788398032742, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1471194591639913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.029603217177616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.530543180883842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9939185330581853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.146404962713889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11019937357643839, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4325408980098673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5598306351761226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5876172984493993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0736698471808575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7099371354507786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4058127993968392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.137798458538945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3528117031738924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3596386634085459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.501100033404259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1209229269852807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7948048988007432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8499724308479388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.305541362489976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.368361343433352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.530543180883842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.029088469073189, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3528117031738924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3884657399500805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6287682742187877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6369860999306143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6383252897421088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.028090303197125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6788626948350756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0425260227753377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36910314575891745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1471194591639913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0460544466729687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13404187532556722, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6781763172386883, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6361115120054737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.779881192214259, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7807204648202175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1471194591639913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.530543180883842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576368838591484, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3254328477168469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11302142800434645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46148928828914787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22274040481985047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.003338760067889357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.773428329583999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3874984704586788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7052933006601322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3254328477168469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6478500896704755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46148928828914787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05686894168054052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3030482948797301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.773428329583999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39816874442412376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3874984704586788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10746326294779379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4308351172517708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2099962348441796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4107600108545679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5847567372600282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25504205128575685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8444071964444275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.773428329583999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20790756279362133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.235562897784332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5207915310058531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3874984704586788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4077077198188066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7727575833468316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.821375213341034, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2714585915029024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11302142800434645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4721563873093406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0005382598267498762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.681401160617287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6867045953935293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1996758627161057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.717713329844356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4995281289692086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3254328477168469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11302142800434645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46148928828914787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22274040481985047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7160804528400293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.003338760067889357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7785320630112653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5816697752607951, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33305335287346793, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.089177672116738, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4028153021668297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8259161775641253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024806407596069335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11090970318137848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8566516257702252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0005382598267498762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7337401167279451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.681401160617287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6867045953935293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5899831030426853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5585342502219177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1413601619795969, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07049775062270289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4298851568261717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3591974076463598, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08026015160358668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9213997452458214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4308351172517708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04059127786532257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4107600108545679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5847567372600282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.059271585059502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6852799243781873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7691174945160637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.578726667710621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.584092816674342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43408229618056005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35924311922923535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.235562897784332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.290726549333061, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5207915310058531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23327805909015564, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2299960762326567, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.821375213341034, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6660850235829769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.026890713070642558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11302142800434645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46148928828914787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0005382598267498762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2865057647906335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.681401160617287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31129104798740803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1329052190747637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32559146661819105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6191436084679223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.622287262045965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5175901112047235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.006958431061256931, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4970389476271206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2915276845488777, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34799797337141714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9099507695324015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.348022079218914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1562975278803345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.010886945751409804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.593036435632381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38295256864049854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2083129248075197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.651973837993152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39383767833926997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5602194439152057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.228841486280551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.969822506616464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.088601995573837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4970389476271206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4499248601026193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12545223544704676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.651973837993152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8484598851716045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2467693939355304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4563644723857074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6134431205569864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4970389476271206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6149025390687864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5255762983686594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3776316788085952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2292360469738375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0190537709149439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8368076648670574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4410790182016757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5128191623266385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9099507695324015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9444979391667865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9606123089380303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.435108851082554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019044219730788348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.352106921302864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1655808831715775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13045584315784303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12079338246751714, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1395881634498428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.022527416781150333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7232777001844644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383852599140387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5187730174650105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7251368547539223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5602607596367497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21327197509864393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7683247976734313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6240454987595707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38295256864049854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.651973837993152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.539478098862478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.022562795761917998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2071052319786737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383852599140387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9099507695324015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1217278746935582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8026978339271515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5373352627093604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23169726042632494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4970389476271206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6667789093198127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019044219730788348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6693591549351423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7187613219381603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3699331701994457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0003757606171755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6018413382188067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3786807660485586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7111616609738562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006682877548436106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6866405467261376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26886004958305176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6776561506958908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6373063507699932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9595485242836346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2742053018779367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.325186185236941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0900906194320719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.096714064481929, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.611952290583432, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09908955339559222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6018413382188067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2324616978678218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.021788864310855176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8971949042789454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5495705775914516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7111616609738562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.006682877548436106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8371588958458261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6866405467261376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10171364474663895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8578623173459381, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6373063507699932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9595485242836346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2742053018779367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7908247877271247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6274228712439596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.196143952238167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6787620214239389, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31391477467786166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3428700304435711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3966577004253842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930896464210016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21186143540410468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8666486170628653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7187613219381603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3699331701994457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46275168737870537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4658601830767395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04265917554760687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5700355442763573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5495705775914516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2506703757937374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9314885624702758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0543300835705578, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6866405467261376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.024192436286681995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6373063507699932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7187613219381603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0055621593018063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5743472164472321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32238951217294365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33568923191573025, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6394757269266602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.860457157973741, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7103970828326112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7832877969376004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3993743315848632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23020878266631972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3280542553746082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.429164306520344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9702028325971296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.221610976595214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1355737509350026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23003509733822114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4913374901929848, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.001766181461222871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9822088110925418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8313827135921685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2988298045123974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6744032866459895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6394613789265393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6514763836475777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9455551866575715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1904618160824971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4913374901929848, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9822088110925418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7832877969376004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.148664502715071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5272184863474058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2877805141564205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7639969828025628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1883032503654083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8040091075993336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.221610976595214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.327042182518449, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2752151308298776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8375652392871813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0931318949851285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7832877969376004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8581761573916764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23020878266631972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36685357590097256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30618903552435334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5876172984493993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5501003963810529, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.221610976595214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.228999036075789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4913374901929848, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17265945106596126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9092434145232168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.270720015477778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4759589506834763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0787109396734384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6749971227969427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9991956343781948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.747369402284422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4107205297694063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2854031400188486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2789863373851387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9059855187814834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0931318949851285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7832877969376004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8355204031354857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3251272300550085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.175779446722342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23020878266631972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5876172984493993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.222775204860128, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.221610976595214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2520150501454733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4913374901929848, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14570023049995495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32359970740804217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7289128167504808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6677129268469495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6394613789265393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5405708774967573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7639969828025628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9201574028633086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1355737509350026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4987213875177257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8598369519669135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0931318949851285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8355204031354857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9160778108387873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2517548366327516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09951656145535415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1658573922652238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.900006757054778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1358053648109134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2521986874715584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2385477246395581, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3294958388450386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.403700656387353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0775245599209127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8357416900265346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18410440445899925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.139734328627091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.642340514863455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3488729050804705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0531689617917355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5932089866849746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21217993578284444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6213871593948137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9685629581183435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6010710959184877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1532458171410573, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8507804784355897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7959247499633602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09571993503947868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1051843863047297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3272700477893613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0912583304387953, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13239611902195927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4679335082133458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5786739284201294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49789076622167977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9392053772533424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3500648265692132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5327792548421973, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0291099074418066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0775245599209127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0279560775640348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09571993503947868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.245322798794402, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.727117358058813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3488729050804705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12082022097634187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5426932552584385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.553742677756745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5593100817928163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1532458171410573, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4909328676489322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795359583009061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.029704866293092217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6609846576372388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15868119749310994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6850633801084633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2726445175904004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6715758654647286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.139688254490539, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.354002178159309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2355699965446862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6268116232633821, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.520640229226088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.023936368566605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18410440445899925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.618060159557878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9536626539612403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3488729050804705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0531689617917355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1739994684344295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21217993578284444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6213871593948137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5608228259081602, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9043580621810621, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2820181355946145, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2454645848433219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.763942639533766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.045718812011275464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4202095684223477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7379494731490672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.8227195328244337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7833937825756732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7450611980607822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2931538509879186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.374646616075772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0279560775640348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.639331179183179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9788333153580075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6212391619935466, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.044519499283793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11753550382757183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9794561707378469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.553742677756745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2922591694876773, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.795359583009061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.877456437130342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8400388093975253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8503579529220661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5686383947458102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6278013592263845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.139688254490539, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7407670277833147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.042624241476142126, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8507804784355897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1770244104546514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0279560775640348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09571993503947868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5564244117739365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.727117358058813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15868119749310994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1413487710143151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6126434849855122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6943926826952254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11753550382757183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9794561707378469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.553742677756745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6933892619315516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41146427487385273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5875792532376557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4895959881071246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15476562953730838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6907507183569103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.212650814264839, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3914426060708631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7318793662501215, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5499174807849303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1418080057656432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.491617672534974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8507804784355897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0775245599209127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0279560775640348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18410440445899925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.642340514863455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15868119749310994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0531689617917355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1051843863047297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21217993578284444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6213871593948137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1532458171410573, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2326880510078713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5330284169108874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.776164141931603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5148739716564026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7739760600385881, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.926521996863754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7411899646620665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.378325954223574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3324580086061053, enabled: true}
  - id: 9960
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8507804784355897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0880421278539807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4137017628494446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.012726247496785303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1051843863047297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.947427670505117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36877869415394393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3904874764472344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6218837843470928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21217993578284444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.660234437905519, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1656257511066754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0279560775640348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09571993503947868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.635623638383926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.642340514863455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15868119749310994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1051843863047297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5160966040744036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9794561707378469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6029459201152272, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08227052913956714, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159312362883515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9514223270370208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4293587879626064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8301520011673761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2944857668552334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48862213537188376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06648307005675624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6266316559625043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8787110650041141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2853360868060759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.54451087051248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6940315665541055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8631439523596685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10087924563725469, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.372342818076448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3546434748482395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3488729050804705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9601794772716549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5287115638041642, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.036561510539365724, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03826455823784858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.799329521325651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22776481424561068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48717712424738163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15275159770316898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9887260069768562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025697665452060203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4188145194758874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5690115161673486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2475263438931754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7623651270138868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2051467301337477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.100354162266884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.523978024944891, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9842657690259334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.271334094293616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4996629571818732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7727920647288533, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03826455823784858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.799329521325651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22776481424561068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48717712424738163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15275159770316898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9887260069768562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.681401160617287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7493881261633608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5690115161673486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2475263438931754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8129945015305817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5163296935191704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9842657690259334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.271334094293616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4996629571818732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.849182928542342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5926668651924789, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03826455823784858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.799329521325651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6549941366155192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4964934179532081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48717712424738163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15275159770316898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9887260069768562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.864990883578097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7493881261633608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5690115161673486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2475263438931754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7623651270138868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3980464499026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.100354162266884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.05380425998114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9842657690259334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15294547646262013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4996629571818732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0229390099228444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0774892065311077, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02990873022616397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.799329521325651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3993666607853228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22776481424561068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48717712424738163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.022195421866893245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8119653938860278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.681401160617287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7493881261633608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5690115161673486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2475263438931754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5453011623644278, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3561177876367054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.100354162266884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4004044623009162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7619968925079924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.271334094293616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4996629571818732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.37171731694144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3896034337295635, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.482087025683417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.252552128181999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9669999365956112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6860919835998841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2413139321845713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4294778442059984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9394984313840973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.164593937724913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.805623302450929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1020367886187996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7043549483153164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5661512908999202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8131925891778662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6148829168486369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2914520252878345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1652387316637256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6627122057994844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.036823645476916855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8546877642296703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4957884541402659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5803373180551934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1729690388507368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2549452650942197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8234844165140673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41561887363287875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.051787026823976845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7806138500625497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.093891149681802, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3793873059798765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8692932152610395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3508510546652791, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8722465230612455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5761091531682354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5113780496967211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.111724470562999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2256612970726923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9523164853291122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8814894901170629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41756607646267024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8279024511524686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16802076571875024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5803373180551934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9148350653082334, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9573340456890993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7320232660988255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.359152909423382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7167567876141399, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8100072691404612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7043549483153164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8558592581996062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.154844356387537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28290189643023256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3627196311739761, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.766790850626135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.569121455861933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1704414457490744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46850876139135156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13433805514385444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.076253141185702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.441731226614957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7043549483153164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8123397150938156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3549352984463421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.154844356387537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.076990866280058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2094237557203607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4367539664914917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.225708765084522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07739601768814519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4474875623587984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9765733173640104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26089395713763697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7726210434268754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0504358624237575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5200196712677101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24390604731126664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8856655862790002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.603249967675635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2013427826800083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41082740998452283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6414870704699802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.154844356387537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0578974213898937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1652387316637256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6627122057994844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27759771168474784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6675991790107438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.941879263539726, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.715397161989324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5203882184222075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14741887511502672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4957884541402659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5803373180551934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8982967598005204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03145407945738837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7862405166112243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08214344222181169, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06167370392476296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4320548462540232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5437399895290138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.514088453812688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6077415772989506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9582866885869703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1506603229953523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4402616047143277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7393382025973281, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2105867686266163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.786337570952133, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5054378867945164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.268251842237504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9331500200926695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.860672400305206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.197630256736826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.489754204189402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8570388449805068, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13840454234936928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0441699254557006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.532823285183671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1329634485878482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5079259305060331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.35358209256205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0340530912331602, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6575226860712036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12557249755128086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7153984698694429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.031694299592405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07452340555847842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1566127274137727, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.6024942441348875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.006083200292341, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07818156964120462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5393264899672615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3505402718399973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5724057795953397, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.984447556043317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30738867296597516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7306141684955254, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.790265642305943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2846815151924811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9301327571209652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.08522309150694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5681708373242156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.613383481747161, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.224455509659102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.71235183769698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5436110582006006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15949818892122541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36081779285361604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.774736053406516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08372514650166574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6097047395749049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41523468381040796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6078203941061826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7228507186812154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21863683481107188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8043675382324529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9106948520208138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.001762986973523395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9702580535691252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9594773294919021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07681724068353468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.074465346668891, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.13444199001591, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.316076454490362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2764986658603642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07773016723205295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5753764118873548, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3333353601580271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.998426040912246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8528787409026972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2713147160940252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33452265861771147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.659942720662359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0412490298159407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4982059510264356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8854201866320794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06739732443275614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8898860784033467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.261176016639163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9043073532190675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16709393791732152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4271396163142909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.410885571250238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8593765740425963, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4736579521504178, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7630948626905623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.448539291623118, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.021994120461249, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19730475117037238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3078803246987438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.131949056847669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8724931781251228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7627651440738272, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5365023524805933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9652651315196263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3761091401358534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9809846128137572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.459572316347732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.593961289990352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4842753125845898, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1377668341082345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4170053715051665, enabled: true}
species:
  - id: 94
    best_fitness: 10
    last_improved: 78
    created: 56
    members: [9900, 9901, 9904, 9905, 9906, 9907, 9908, 9910, 9912, 9913, 9914]
    representative:
      id: 9804
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.3528117031738924, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.35540058369614225, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6727247153705521, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3884657399500805, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.501100033404259, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8286754316365448, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7011820599402143, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.19621134505363996, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8499724308479388, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.647333791430794, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.058703257907036, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.1471194591639913, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.530543180883842, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.6781763172386883, enabled: true}
  - id: 119
    best_fitness: 9.574069364840282
    last_improved: 96
    created: 72
    members: [9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9965, 9966, 9967, 9968]
    representative:
      id: 9827
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.08026015160358668, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.16807030057690478, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4308351172517708, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.04059127786532257, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4107600108545679, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5847567372600282, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.059271585059502, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.003338760067889357, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8444071964444275, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.578726667710621, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5447804752391018, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.43408229618056005, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9489138913558928, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.235562897784332, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.290726549333061, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5207915310058531, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3874984704586788, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2871729573849836, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2299960762326567, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.821375213341034, enabled: true}
  - id: 128
    best_fitness: 10
    last_improved: 94
    created: 78
    members: [9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930]
    representative:
      id: 9856
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5460113785859542, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.0672332741980326, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.41894816486807285, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3935134538582787, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.6048329958455443, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0239099337559585, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6094333339618063, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.088601995573837, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4996136943378877, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.43633412201149996, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4970389476271206, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2912038401225368, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3785120020916619, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7142536288020652, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9971170145864954, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.2568145600934137, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.6543036998010408, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.13668317430246324, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.025716814065053606, enabled: true}
  - id: 147
    best_fitness: 8.375803246125079
    last_improved: 92
    created: 91
    members: [9931, 9932, 9933, 9934, 9935]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5699989896659766, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6785602492720151, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9866777435528531, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.147089291418334, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2779443475512357, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9698553629756617, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5388431380241467, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4334051889038943, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.30744011798834203, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0174968854790705, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5036244408823416, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.604846700503928, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5004687631944142, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9272448217923132, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.3604808694927333, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.0168039072494106, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.9440809774992438, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.012512550038660697, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7459789588505074, enabled: true}
  - id: 150
    best_fitness: 6.70475215927934
    last_improved: 97
    created: 96
    members: [9902, 9903, 9909, 9911, 9937, 9938, 9940, 9941, 9943, 9944, 9945]
    representative:
      id: 9818
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4220479210810425, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.24585285970391568, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0931318949851285, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7832877969376004, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6246257839644094, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.6744032866459895, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.23020878266631972, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9252910409731243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5876172984493993, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.221610976595214, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5179307291412782, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4913374901929848, enabled: true}
  - id: 151
    best_fitness: 10
    last_improved: 98
    created: 97
    members: [9946, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9969, 9970, 9971, 9972, 9973, 9975, 9976, 9977, 9978, 9979, 9980]
    representative:
      id: 9895
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8303012865544104, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8083654855091189, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8507804784355897, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.1207276911134785, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0279560775640348, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.09571993503947868, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7441793846101907, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.727117358058813, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.15868119749310994, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.11499182151295795, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7226617640782915, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1051843863047297, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.11753550382757183, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9794561707378469, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -4.553742677756745, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.14188913588353097, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.01540028142776606, enabled: true}
  - id: 153
    best_fitness: 5.78335598785797
    last_improved: 98
    created: 98
    members: [9974]
    representative:
      id: 9843
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1928004806356054, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8383100723587464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8742831097345236, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.020164046071693427, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.7943771497159733, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2771460842743625, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5502022460569829, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.134013618566005, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.1863999144345376, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.25361756745435454, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8273538737797935, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6940944574973866, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.397490818315753, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9927839572219119, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.250309093762453, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8443955892767836, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.5259379677045835, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2851739289192173, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8295677899944616, enabled: true}
  - id: 154
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9936, 9942, 9983]
    representative:
      id: 9885
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7262609916778586, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6823461408799346, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5329654457206268, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9103880162538494, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.053448920931998434, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7199208364681453, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7533506549613878, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3034961471937987, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.104272562795259, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3505745996601424, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2499857891622057, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1521613586230952, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.642323797536508, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7922040447705252, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7474308814560032, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9806860315816867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 155
    best_fitness: 4.061742989264755
    last_improved: 98
    created: 98
    members: [9981, 9982, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.675021191835943, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5185333791882867, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6950123531768462, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3784611244222882, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.404898775618332, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.26110330114203717, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3841004046155838, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1250451780222292, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.338090942682128, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4220281314142422, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.6136093959846771, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.560460803709294, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.676049548344815, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4305277750723968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.193462709679117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.4214787422237922, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12931732419715336, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7890912192084982, enabled: true}
  - id: 157
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9939]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.013858512335144, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5754934541539117, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.027877438056613, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5592955572590794, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3077816655823136, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.4545024508459505, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6763049912076948, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4731881955944885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.735752186578404, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.463062071592946, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.074027404494799, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1467981279189456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.242328204383396, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.171313590275848, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.640345922808742, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4296061584371105, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9104093099004223, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9588767409155001, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1705297979003095, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.36701830725769713, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9947]
    representative:
      id: 9947
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3294958388450386, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.403700656387353, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8661224246168229, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.012454976843344123, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.0775245599209127, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8357416900265346, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.18410440445899925, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.139734328627091, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.642340514863455, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.37690388681839043, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3488729050804705, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0531689617917355, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5932089866849746, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6050492362426851, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.21217993578284444, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6213871593948137, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9685629581183435, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6010710959184877, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.379348962677654, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1532458171410573, enabled: true}
champion:
  fitness: 10
  generation: 10
  genome:
    id: 1031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7749966862034787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.131267595835749, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4070040174052556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0502875615417744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2805355116567779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11180021929613315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7889882630526959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0623649346533615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8644853885150265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6617451491658901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.386946517744826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8593590629557836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4992069945974063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5403284917010958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.296994035639222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8024809273749817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.728781507588475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16532587829162207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615282250047488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.187714649153535, enabled: true}
history:
  - [0, 2.0396937035001557, 0.030998973840117416, 0.22774136910950238, 0, 92, 3, 6, 20, 0]
  - [1, 5.828788597569289, 0.1648084945412562, 0.818535106350177, 0, 155, 3, 6, 20, 0]
  - [2, 5.828788597569289, 0.06907776032913905, 0.5880029600607739, 0, 200, 6, 6, 20, 0]
  - [3, 5.916634589479432, 0.2063325830932131, 0.9545689358656936, 0, 328, 6, 6, 20, 0]
  - [4, 5.916634589479432, 0.2871963128707871, 0.9319138362023058, 0, 400, 8, 6, 20, 0]
  - [5, 8.002244892333254, 0.8470823016708064, 1.7731305953428027, 0, 563, 5, 6, 20, 0]
  - [6, 9.686608626075532, 0.8870870274762518, 2.145336727112599, 0, 682, 6, 6, 20, 0]
  - [7, 9.686608626075532, 1.147520744814046, 2.3306533794575266, 0, 719, 4, 6, 20, 0]
  - [8, 9.972904576642739, 1.104014102431245, 2.1160970075711383, 0, 897, 4, 6, 20, 0]
  - [9, 9.972904576642739, 1.019394503587363, 2.2066463334343496, 0, 959, 7, 6, 20, 0]
  - [10, 10, 1.6207754573702453, 2.5571447576035293, 0, 1031, 5, 6, 20.01, 0.01]
  - [11, 10, 1.0820222908216586, 2.330905476512444, 0, 1140, 8, 6, 19.98, 0]
  - [12, 10, 1.0821809260475987, 2.010392175271968, 0, 1215, 10, 6, 20, 0]
  - [13, 10, 1.124839355212637, 2.1574996653652616, 0, 1314, 8, 6, 20, 0]
  - [14, 10, 1.6457869447562141, 2.579760759353997, 0, 1410, 7, 6, 20, 0]
  - [15, 10, 1.5459035051586898, 2.403107112156941, 0, 1533, 8, 6, 20, 0]
  - [16, 10, 1.6634290719233338, 2.5090515846757415, 0, 1600, 8, 6, 20, 0]
  - [17, 10, 1.8305489758840856, 2.601620965928473, 0, 1700, 9, 6, 20, 0]
  - [18, 10, 2.1299010852554296, 2.8967274340795814, 0, 1800, 8, 6, 20, 0]
  - [19, 10, 1.690117601586254, 2.8776964897791615, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 1.9205768255744935, 2.764821148631001, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 1.8277799979348635, 2.7266582867794655, 0, 2100, 12, 6, 20, 0]
  - [22, 10, 2.1267720108623944, 2.983914199091844, 0, 2200, 12, 6, 20, 0]
  - [23, 10, 1.4993270431861663, 2.5330856943715445, 0, 2320, 10, 6, 20, 0]
  - [24, 10, 1.9070301326986918, 2.943950404082773, 0, 2418, 11, 6, 20, 0]
  - [25, 10, 1.7503995435528439, 2.8236002369093236, 0, 2505, 13, 6, 20, 0]
  - [26, 10, 1.9779196206752503, 2.8962906471153613, 0, 2600, 12, 6, 20, 0]
  - [27, 10, 1.6423986867923535, 2.8336725111110064, 0, 2700, 12, 6, 20, 0]
  - [28, 10, 2.1098642645441985, 2.955149201858398, 0, 2800, 13, 6, 20, 0]
  - [29, 10, 2.2098418572907845, 3.104243788868457, 0, 2900, 14, 6, 20, 0]
  - [30, 10, 2.1907467529069122, 3.0099187780659458, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 2.5276573067571304, 3.223731605029297, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 1.984363152544897, 3.018360225896147, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 2.036114665948369, 2.9379366871633463, 0, 3300, 11, 6, 20, 0]
  - [34, 10, 2.158875318256398, 2.988384914958668, 0, 3400, 12, 6, 20, 0]
  - [35, 10, 2.0804764012311194, 2.9764195565314764, 0, 3500, 11, 6, 20, 0]
  - [36, 10, 2.1863437316331495, 2.9439246868113695, 0, 3609, 14, 6, 20, 0]
  - [37, 10, 2.4027505777129385, 3.0089385365291457, 0, 3700, 13, 6, 20, 0]
  - [38, 10, 1.9780739023183673, 2.9828263520829963, 0, 3800, 11, 6, 20, 0]
  - [39, 10, 2.2670828083894805, 3.098357870372384, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 1.9864592497667266, 2.7508092725367397, 0, 4000, 11, 6, 20, 0]
  - [41, 10, 2.242491121254086, 2.9194633224412314, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 2.474581683684103, 3.216171627886814, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 1.9942983851780685, 3.067267185066679, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 2.140537434293375, 2.9454103205160607, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 2.024691299514507, 2.9094987494326943, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 1.870549560308083, 2.7697655890134905, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 2.122681533752773, 2.9824364908433973, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.879956395304483, 2.7439986424028424, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 2.360960663831106, 2.9980193294137196, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 2.4460662048324098, 3.407728111482979, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 2.2282277127364996, 3.330728359456832, 0, 5100, 12, 6, 20, 0]
  - [52, 10, 2.604421093075965, 3.338407937609987, 0, 5200, 13, 6, 20, 0]
  - [53, 10, 2.339333756447788, 3.144108922677886, 0, 5300, 10, 6, 20, 0]
  - [54, 10, 1.7987653928989595, 2.7145925046280808, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 2.1522928973747493, 2.941819056131225, 0, 5500, 8, 6, 20, 0]
  - [56, 10, 1.8478767126307012, 2.8254751973256953, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.0795540237148584, 2.6935572822172604, 0, 5700, 11, 6, 20, 0]
  - [58, 10, 2.0727789336374407, 2.8582976337530406, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 2.008838555780467, 2.741321801701394, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 2.2169415821864487, 3.052940892117741, 0, 6000, 11, 6, 20, 0]
  - [61, 10, 1.9941539760137301, 2.804005191886367, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 1.6732027379636656, 2.7371216489903953, 0, 6200, 11, 6, 20, 0]
  - [63, 10, 2.249884433833861, 2.826373154881458, 0, 6300, 11, 6, 20, 0]
  - [64, 10, 2.4175960678872848, 2.640936334567504, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 2.318414683520326, 2.7348263991543504, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.9161384817752554, 2.5733564663125685, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 1.7486195820151422, 2.487299680722374, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.8999594749582465, 2.6564599454117728, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 2.0257608526795097, 2.7123225925751204, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 2.101119103476792, 2.790394579679534, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.895049058847176, 2.584561258223455, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 2.355513977180042, 2.8320755096221952, 0, 7200, 11, 6, 20, 0]
  - [73, 10, 2.1391585552254364, 2.921750596644705, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 2.8512543525426457, 2.963400597508025, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.3717909722138195, 3.3323590011170414, 0, 7500, 7, 6, 20.01, 0.01]
  - [76, 10, 2.189444237413652, 3.2341646985855332, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.3806758068597818, 3.1678599314502827, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 2.3534162712700435, 3.078106682517537, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 3.0030283297099265, 3.403575229815245, 0, 7900, 13, 6, 20, 0]
  - [80, 10, 2.5423264533432293, 3.146467722638022, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 1.730352068677667, 2.7337864753997247, 0, 8100, 10, 6, 20, 0]
  - [82, 10, 1.8372803869476664, 2.850018106446644, 0, 8200, 12, 6, 20, 0]
  - [83, 10, 2.222817592854615, 3.1359859095124185, 0, 8300, 13, 6, 20, 0]
  - [84, 10, 2.093657192881528, 2.983149970626142, 0, 8409, 10, 6, 20, 0]
  - [85, 10, 2.6367697114780064, 3.210250409261216, 0, 8500, 9, 6, 20.01, 0.01]
  - [86, 10, 2.4524569335679067, 3.240772173859256, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 2.4219919452476946, 3.2050632653400744, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.790351330009019, 3.3443942376454876, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.4333673981907435, 3.2665758670828824, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 1.9194150452497394, 3.0455956625614604, 0, 9000, 12, 6, 20, 0]
  - [91, 10, 2.364194593633075, 3.1981097173481747, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 2.0773596248683193, 3.2046676786410275, 0, 9200, 9, 6, 20, 0]
  - [93, 10, 2.5569091291443033, 3.3308245312265043, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 2.2978019075411353, 3.141614526767644, 0, 9400, 6, 6, 20.01, 0.01]
  - [95, 10, 2.1889072932996094, 2.8861465803890645, 0, 9500, 5, 6, 20.01, 0.01]
  - [96, 10, 1.6768394710703234, 2.703493197185545, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 1.8284040762873297, 2.85084107789424, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 2.269050012396937, 3.034122625103615, 0, 9800, 11, 6, 20, 0]
# checksum fnv1a64 523b932920043b63
