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

rng: 8104235378643769643 7805310155821992076 5652152774138727282 7323900792127848547 15972338997896922471 17439634112391095300 6618028179679127017 9565370902298176995 7581249156815685012 3640884507007449995 14449467482864315089 1025303189412844365 13055653974783260974 11748147920288743598 11607882896891964821 4815696558761927345 13236044948055188193 5781405642929384222 3084752236335842286 16420556255178421890 7375693012177864974 8602494434046656416 926767711155240911 17414959309037292411 4629004534585111183 14836250910932861881 17729591654267870390 7014329138642474514 16473459101306907148 13708671866190922448 7511575225212503844 9827201763159139999 1430073309813120738 5931695433884377729 17259027812079589464 13418770853138987559 8712272066306289086 10108515239405690113 5960001892633112840 1269019744765361758 10434230873748009662 16235472326286337407 339665570685863276 17049023964625420846 10243799585007660221 2144270594432643296 5195421488781535676 10765095709878257768 5487387670240899335 7806509623600389842 9243351482686749971 8091040025716688383 6160430963724923290 5720577402637900343 1549283265207988024 13029965558538797310 12520430544733194497 7994007039684658181 11515419376915337329 347924337550672685 5688032746702623558 18186984200841367449 18354980701568896719 8478996555939227824 8914159767539627476 1494581246263123054 14832012135739575015 699386473632958471 17811491306313611570 15960475142597794856 3805402952007856902 14645093838524532544 17527598580884362080 15201876487086165418 3170973488223582900 3713114848118515346 13609654995530302972 4396200019771352735 10258531200369895613 2791934164558907209 1554044658930172146 4759956370145729076 9682207575167637650 9626639891485764586 2274755669876066363 2108205700772623016 16234886509754375258 15505279833758689586 6007438836322653190 3228293990139419849 12476455429871170958 17444747499838603359 2415399960630036901 12189128258704562037 1503515378074076089 8521587990742491276 2567552590965990955 9294958449259613689 4834938229765834015 6203964946362275448 777360924448999517 15331115165744691214 8846381122183724211 10417385288480095819 11131097138517364308 10300126449447186264 12111220553840013346 786668005819658813 7888360968586562237 18149723925448021396 10611886947514179895 365277022202263342 10094462552018459758 17980888107133498084 16029225775213298902 4135065015570174322 10134272668697260676 17957772054424707319 471889033949645845 2394200222084125842 3324149929449334082 9376200879905381867 12000210796279811829 17831169813310800890 6619306631797750400 1146764716121494297 11345310019883765885 9186254073161804659 15882324036571909003 16632680050571386055 17951809709837689148 762311480442979353 17445655942306290616 8071987265140917068 14905020451217189366 3579551087569411751 3872998807101700404 14939141761516013536 17244793228549984365 3534286809414353689 708794020797028321 11551556644289925392 5224752335838238181 17956776764351706986 6669720002427936158 18307832547225335681 16250539140145213408 509062948107539507 13665961853762877700 4140022860957296148 12139566064266473093 10146423669539078095 14522708189356142699 15233054641443426318 10216492083857871126 8399203546145989726 4407686402419022591 5922930478677372125 6679892025272618316 9288781695180433667 8243589321359460574 172944599494896445 7585811098537289480 17122903249877245695 14875557996875195955 16481081179393273230 210029662075981240 10610617378975064406 11605550249401602747 18213202687607807776 16761130482974204339 6377527870067995094 17011391369138854887 13771384935910270854 14978888558467802802 12325942257917265880 1264964626446844692 5571342296606585774 14488869774659973383 12563448008167613653 17148686540800735701 5837857822051876985 3318364140812960500 2723398942218285185 12972344741136805445 6863951001348679336 1957192283756059852 115650142530285021 14237549726934527657 11915093503333399677 5550080817073898455 14787094520544209604 2477020606464761362 5415452244044710729 10771986695207241968 16741419129590504011 16699641475138572998 9795771022419067210 10755234360710266502 2073401902477386996 17628510324430380600 5615243185697838050 7385240047181445544 17149708430910599577 14610765692598456323 7669875518008753563 3231719368390068486 14843593068826234111 16902990182956723547 17932199645667508772 8285337498358199088 2255033370543170129 6840723655520816009 8822314077048385060 5295309175904764537 6536830307057522807 7825705352579461490 5043791037611188650 16662257268308413663 7656615639973823134 3748019718226824031 8837001129767728265 6999878833068695112 7014477228110425833 7409095411169402125 11638814992600164740 9648165861359819416 1580096026729977102 388385447583396961 12234618784871067906 9817230830574594491 3923308270190090515 18198850390298310605 17674421772280674497 12376718156401631363 8037562464247153832 10138477075377557501 14697244708159329209 6153018192618008754 7052155212760027973 7985803709175038041 14423500692493317408 530598026248541802 1169906476429162027 570608816318028591 18186366949529087544 561464266970425686 4187598755652744671 2716251188033064721 15997225227540743514 7773558506491311922 9358788283001871576 9569473894904291706 8445415273115878143 983119897568826339 1012498923538120337 5399738912956083430 4552786164740114083 15247842136405239898 7196532599382146300 6803932168064030364 17236010590511077424 14547524449753705877 16961022209613790043 13278976072936482736 11608343320257817379 4885059879368277165 12208860476737060934 3049324889029394579 11863917974758051141 12537624729097317757 4137800948221689801 16907758581281239226 332423406598856035 17347458894243491966 11478511281609821909 12065865589281132291 15536361444770671414 11069799297518661532 12006040714971164235 11407906160520614423 4260409600013355520 15595902215773604849 6922349973073480193 7235238099714255267 10370479558537004876 11052841867985983527 7960313208386231427 9883894374325269292 4548692188792089297 5260071396157383359 18318165096561417032 7606437604622360302 15284856197594729366 15511764504923400626 10525077630483892656 14220611718149576979 2712341552994842071 1107571017977944059 17610267411888305128 9427805090655012787 17590469790972772889 682556736558708297 4430471804194372586 6179877549635848979 6542261971700468486 13102420979327614157 16519694726408338979 13821272434384129666 14588963286007489876 8032691263563403211 13317508821275783458 28
next_genome_id: 10100
next_species_id: 200
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 6, 27], [13, 5, 29]]
  splits: [[1, 5, 13], [1, 7, 11], [2, 6, 9], [3, 6, 12], [3, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.774027081571378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3058843276704923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2555544382646748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46707336594850446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0063648935046245, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8667970747506573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166354856666215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.301939437942579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.187593009806478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9957018336348957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019541350241365496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18443886298346787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.321898980450921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1866259270417334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30007487465382066, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1909786135851737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36095496424909546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06174888329150674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.774027081571378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.875889556433894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5800976757417913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2376884956345777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456998540451973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9957018336348957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4466632646091908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019541350241365496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2455448154161695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.321898980450921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39242900046963836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10526953602200062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.028697056194392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.268147471300595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8852398222410449, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30007487465382066, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3071519504175795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.187593009806478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7865463793768397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9663284513530233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009858101518292917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.147732543545203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5024077574052004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.557858727361968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6079617115801632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4678810974471569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.852519539377904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7268537407783167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7485148934220403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3619726174639923, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.116724592232618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8497086860034582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9086761592486636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.62796139886731, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5023662158275415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506591734996993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14089456322299987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9663284513530233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8742034086419299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.147732543545203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5024077574052004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.558573111724943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6079617115801632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4678810974471569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.521093072183436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6752562894832326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1321022720259952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3619726174639923, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0970107288392885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.647836433013823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.187593009806478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5772486569663817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6830587858668731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3272630154572496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019541350241365496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18443886298346787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.321898980450921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45479457895604547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7268537407783167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9315551116112797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30007487465382066, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.151761625051705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2156615938221234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14969541259489716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3208399499952647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9957018336348957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019541350241365496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.02562832753211758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.378985512181121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4963019589527793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.665073462460786, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7268537407783167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16665267722022448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9315551116112797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30007487465382066, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6474513013583887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35903997447909186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45349907884422813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6589297684456139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24719651467321713, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3071519504175795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4873751890442537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.512198964737091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.572016354177514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4218469553713261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009858101518292917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.147732543545203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49912033006569756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6079617115801632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0578943344750265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5306160751598226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.774027081571378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03823558817425654, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.013466108042741, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4916954254524732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2264065733486564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9957018336348957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3146936405874933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17397219818943463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09627375636180424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.321898980450921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4963019589527793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.783085222439636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7268537407783167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4033766782183696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.216915347250529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.9397686286203903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30007487465382066, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5174355745130974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3405199087659987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9663284513530233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8742034086419299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6793436228634502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.147732543545203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12748761908105205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9991639760875277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6079617115801632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18125135399960512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.362592669626097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0832415072878936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40659657789460024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0628054034663459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.626055852282037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2631270312971115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6793436228634502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013423172665548266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1410021168126432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.0861297206332665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40659657789460024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4932927766051725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6005531843981944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24151191044430137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6793436228634502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6010802731115136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35903997447909186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6983667322522835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3071519504175795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4873751890442537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506591734996993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9663284513530233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8742034086419299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.147732543545203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35903997447909186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.037695320053694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6079617115801632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.523008546359556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0628054034663459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3619726174639923, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9194659454908392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6741268613171254, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9239750172160464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.504663368583412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5860813549065016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7457561578217567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.793740138059909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13875702824013092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9194659454908392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6741268613171254, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.01864869660058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1804356952520534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16497271892139778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3476102957282599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8279016594827553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.252805776676716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3464897937753868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41770114869389324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9579559457080971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.843624854598186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10261879877723845, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5602444024380764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21681211286521185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1132507168262614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.32623342477237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.243694644913099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.30724889273202516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517496476070369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08485689157040766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5565212930151413, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0383461828552143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9354274079440223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.017604931094599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.489128897840157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8571010772774965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7457561578217567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.793740138059909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8107548112464558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9928035757731706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6246718600922064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8467355495819602, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1652774017820695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.277660367968204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06228897649235551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.42515873269446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9238398510778333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8107548112464558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9928035757731706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.694995187994151, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10264317172531601, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6741268613171254, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.356954386269919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0606795905075606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4883110496544325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7428999392928899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9962634790860168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.043749489937544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8571010772774965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3013871817662035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7457561578217567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.793740138059909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0350876177511195, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9928035757731706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6246718600922064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8467355495819602, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1717563576545857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5151725690382044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.060559598885979504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.012602375602363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5045869056311147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.129729892885897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3893749518844305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6741268613171254, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.356954386269919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1207961205404464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9539955568088168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.043749489937544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8571010772774965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1863863891975241, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7457561578217567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.178936015016527, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12262271664582747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49725848513604665, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6246718600922064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6210441877836679, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.260428609129187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.137149499188041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4007173812539303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6858034124586013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8096396961855667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.32623342477237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8426119559647571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6515158603113675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3006316054929509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517496476070369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8491322416776792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4382558918101163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.566936299734622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2798303025405262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04027226104542797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1259161679627502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.689364567345722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.080277794700338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.077348909397065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9181897369345584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23697306535386473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8107548112464558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8491322416776792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457481121830055, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.235432899373822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.137149499188041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09239355180155595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22096120083290627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.32623342477237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.012049805280866632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8426119559647571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06873634603440659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8056666495744373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517496476070369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6688081115114346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694916736866046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7791883564663753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3180566842519349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5753277353765618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.30724889273202516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.271350209324147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9579559457080971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.84036370897708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9455444057281037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14827305113509737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5116540131076075, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9012791126198043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2249195984571991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29247606716162106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.32623342477237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20261901437314234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8426119559647571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.252805776676716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.30724889273202516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9019234116799193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.457823579578135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3139684832699411, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.071610598676725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7604039747539549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8016858669654616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9671134917776658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.252805776676716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8753161455090046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.634099198820785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9579559457080971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654498578724723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.606563672023487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5035180801654251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457481121830055, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8307812184129002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.208030965125835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.177207857150368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.062940846951755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06158162483940145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5046195296365344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.197472899716505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.221984262521886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5597178017087763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6741268613171254, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4400014763633044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6173998779203687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2577559499509454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6926689151117424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8426119559647571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.30724889273202516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.197472899716505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2220695144061544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4661813211187025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.010011168470097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608024999418662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5528402715419992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.778469620782187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08151436128572653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6873013716171856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.279926636575733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3506143472790581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6556188751241296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.398635395636794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4692581884495317, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3743986460780615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9318890643277422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643799802893942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.055519992723929656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0837216788382817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2102187037758505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9029681692377185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1261198791170801, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.843083598264925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9051002676750683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3506143472790581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33329418393549426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608024999418662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.398635395636794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6873013716171856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3743986460780615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6397686741951799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.055519992723929656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3485367858140025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9097019458014262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9388677522898138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8152912877580145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5211989948962517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37988415588644553, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8669682081140144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643799802893942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.055519992723929656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.589808254673966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.067741807250187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3237583762320695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.349734896592493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29216268273294044, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.201593923252376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643799802893942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488617693357663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08049895114897765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21977085364638513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.632601292289019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.067741807250187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.398635395636794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5817754500218484, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3743986460780615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4094265247172113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5666084909895157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22406673856533382, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.434953325037839, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.067741807250187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8995815901308322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8285968033910835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4661813211187025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.010011168470097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45946869371621524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705625956782316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1501753094724149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608024999418662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5528402715419992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.778469620782187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08151436128572653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27696711408169844, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6873013716171856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2568436818918177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9896251923023787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.759263872272721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2906050464409281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.724612289518255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5911484965172987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3537909568384052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.398635395636794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0104816520708262, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9452348169089728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5128083189226358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.89163068660126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.067741807250187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.903928951740935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5091001326523856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4324958598609283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9613938574416128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5528402715419992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10933566638907088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.227824059846101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.824385154166455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3855199230136996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8763014816582871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4354628821258375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0742372361850285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08670428104442944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5607049807118895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608024999418662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9416422644021021, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9409712040959783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08151436128572653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5154521966502267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.575436260733633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.830892546922724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3580165808808184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4969715938337846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3308673076961152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432006769083891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.002668257751857972, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.152125962677725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35156687182030527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.348028082538569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27044244578205145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2867284038962481, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.024402188939808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5957349788672024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.576421254619585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3950066793918406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42426570277442094, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.174954343016018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4683536743996357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5128083189226358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25049814648062935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5277535124715356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.778469620782187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08151436128572653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18378590851013685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9922179239667908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.637865044465271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5078563419046385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21262836151704767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7468967543320169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3506143472790581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7502508519942912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5303533935599809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4436240703642635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40964441787299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.5295216265355815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.398635395636794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4373756265390909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8628902287877978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4661813211187025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.010011168470097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2957668665513385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5860908904771189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6216899609004626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4324345453624938, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4969715938337846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5248067168259548, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7402231540548314, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.609857955770843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.845712583013739, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11893961651235552, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6911701925315255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.257537643468017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.174954343016018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6490666636719888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488617693357663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5128083189226358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4969715938337846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.052101687558638365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6511018227143619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8479072184662032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3506143472790581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5056500406570716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3989532659262007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7520825833172305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.680013372994049, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.150970550690141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1963330715271754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0427370190843375, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39438036623453543, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5617685302923812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.174954343016018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0030224587729558994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488617693357663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5128083189226358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3537021120138384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4969715938337846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5528402715419992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4037149180683206, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.756572416213488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08151436128572653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33525767824058217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3302286100112983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9829356728059127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4661813211187025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.010011168470097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.591948502941956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38685003826717473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07580509651350492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.778469620782187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08151436128572653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6873013716171856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5766614987213523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4661813211187025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7878679707485858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.037815341980774755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03742268273572891, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3654819534036702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608024999418662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5528402715419992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11573481661761376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.778469620782187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3718776578027847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.619046238337674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.655047304985465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5819409069257937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07478432427197595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6234435577479326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.594749707173359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6488689086066776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.655047304985465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7373631825557703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7873079520204845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9656739282028264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6234435577479326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.594749707173359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5760237526005185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6488689086066776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16799718437948136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4653671126143597, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2684121947249554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6987221630019183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9696159078638654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0904285481469034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6033965487914577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4301679170364981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.7261219303224635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4159716606486286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.655047304985465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5819409069257937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33196499266425944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.027631304267314277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6234435577479326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.594749707173359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7499831405116875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.320349281134596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4031405080465453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4501626488912835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8637137961463215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2636793573426641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6033965487914577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8786850720207124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10198451750267876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.7261219303224635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4159716606486286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.655047304985465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6987221630019183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19893147682675982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4615876120814609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07478432427197595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08396063880976552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6234435577479326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.910859000337159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6488689086066776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9219381440041716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2684121947249554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6987221630019183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6698605952567975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3875128567021413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.833699859596126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25753484149384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08136714212322405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05918366783400639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7290838190335072, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.7261219303224635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9541615524212825, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4159716606486286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7311471962964199, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2684121947249554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6571294488297728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6864704104080244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6033965487914577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49337151889228625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.890511064090891, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4159716606486286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5961621603892553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27780474574439395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.61336914147539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5819409069257937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07478432427197595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6234435577479326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.594749707173359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.3835798086985385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6488689086066776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3874504894326445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6987221630019183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.596961081275453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.961242295549256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05583972073709529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3580787839819246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3946607307339892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6033965487914577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.768285651087078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.7261219303224635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7782616274518515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4159716606486286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7728098105409167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183713549853726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.105107634524443, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9960349196190172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9147505652269887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8270663958592124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.480401862478443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06021040954514317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12176321093239761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.349198603731005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6652738297833785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2255607040766623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.541463174756287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3105300253475569, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.882452371704461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7728098105409167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5701065571455755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9141848130727646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2567476328838615, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7553734545815063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.766333468560964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183713549853726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1399302672296487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.810810703360392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9308884276114942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9319424499078366, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.403954978587249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1247581493680099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9983117462105825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.293703927927909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43638379430780094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7472663592335171, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.19611240030937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6652738297833785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7341084305712837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3105300253475569, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2567340812993573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4423670462348417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8118361115294758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1448035621986064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2177582325570014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0305653003590465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.273554930866062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183713549853726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7341084305712837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3105300253475569, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7728098105409167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.931316342777434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.19728647392312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183713549853726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7219671998038186, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.230620223289363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9960349196190172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8802544816592819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6254625979805872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.664926446975177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7281046835908658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07531480504805599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12515952321728205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3198151101397526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.349198603731005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6652738297833785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7341084305712837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3105300253475569, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9960349196190172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.159044812419353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5908138431912873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3428833592131433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7281046835908658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12515952321728205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05183180925704578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4491815887130771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.224983477978575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7115102301523026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.541463174756287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.502297032864582, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4248758962066956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.159044812419353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6404122533135184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08455899548863632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7281046835908658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.057855063845226595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09295176036688035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8098851785251029, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.349198603731005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6652738297833785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7341084305712837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09842217930129601, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9556837487272265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8802544816592819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6452803663018448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12515952321728205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3235838340133447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4491815887130771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183713549853726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8223570063568038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0426686542658996, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3054806533745023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.159044812419353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33993508712714543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13294249493709048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2960377140115607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41079565401076173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3560243163621484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8375429122404443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3105300253475569, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4195757668661733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.927470237416081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.159044812419353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06021040954514317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08200936449666107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7203421973835984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.569948286037063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6652738297833785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8306825043889886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.029503162710588, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2760839490547315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7728098105409167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.538872830379812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9824210839102776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19901450850845578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.171114448258118, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.105107634524443, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.296593363234858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6417531290601861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9269555787722001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06021040954514317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.349198603731005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6652738297833785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7341084305712837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3105300253475569, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9759949629444671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4996380160703917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39258442006317396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848469042107477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31421697888000244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48423665316257714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33623217860621646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.049890087375116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2885406007345885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.835797227892559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0186782640740908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.384099490567879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06294306088260093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6987147681507904, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.201814195919901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4996380160703917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5825514310751986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848469042107477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31421697888000244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0572590512532767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33623217860621646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8117042742585177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.86347376530335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.835797227892559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0186782640740908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6682462967073466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48809596325330784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2412891509602524, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.55160544781533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8395137741718015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6729026366484643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09438014877538309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848469042107477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040840035173748096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2098376833004503, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2509548943149901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8117042742585177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2885406007345885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.832294363582207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5166443777185065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.384099490567879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06294306088260093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6987147681507904, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8279686993069366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3841763344931672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6729026366484643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08589588475901379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4312536517176824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040840035173748096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7465603152409476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2509548943149901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8117042742585177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.289225256304117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6855391889585873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6058895863530307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.162716910613842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06294306088260093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480629598490548, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8609589111986156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6729026366484643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14648763728027386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848469042107477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040840035173748096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3815240110250484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7465603152409476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2509548943149901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5174343077647305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8117042742585177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8094053465517955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.983063282537397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5229160080328918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6058895863530307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.384099490567879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06294306088260093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.926995014667644, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7959028039265422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4996380160703917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14648763728027386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848469042107477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44869788938172994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7465603152409476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2509548943149901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9882535601150124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03892791437039711, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04311027654770749, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2885406007345885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5229160080328918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0186782640740908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.384099490567879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.014364338268573223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480629598490548, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8005348941101031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.624365471698649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14648763728027386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21737599075579678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15707053640122642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040840035173748096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1591272041933034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20187956117503214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8117042742585177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.288768730880699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.37818072969112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6058895863530307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1249438332305473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06294306088260093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0685157813303836, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9759949629444671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2310720796378156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39258442006317396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848469042107477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31421697888000244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39168539294708127, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33623217860621646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.049890087375116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2885406007345885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0319496661335814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0186782640740908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.384099490567879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06294306088260093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6987147681507904, enabled: true}
  - id: 10089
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.503379729016884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6729664873709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.342743883313591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1941030134414785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2275913719548754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.475276027336442, enabled: true}
  - id: 10090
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.503379729016884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6729664873709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.342743883313591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3939419825598871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0271043141421639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4653935498244357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3836230042633573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2814147866829957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1902881720044179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9822420410962219, enabled: true}
  - id: 10091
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1128729669811126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.503379729016884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.298785526694575, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6729664873709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.342743883313591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1941030134414785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6707394447688866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2895595748231796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.458009238885722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.974071359962781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7788804629352173, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2275913719548754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.475276027336442, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.515146982867547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8859968172355517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7899759645916156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3528969929734783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.7421115149821875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7645769020225457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.9848541193863434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15840867690186133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6108539577228607, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4631086837126002, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19041426133088746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.503379729016884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23229120229021594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09556000075277093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6729664873709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9442802649843154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1941030134414785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7645769020225457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.490737193869306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2275913719548754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4631086837126002, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.117191279101528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5974456635378183, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1627521383675465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.342743883313591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7051050178042424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2670738351611618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9706460336568967, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2735385964205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3089458902556812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.475276027336442, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.503379729016884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.08411632089606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9240090136947177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0888414985573736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.956511453216909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7645769020225457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.282930336566573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.099435753753718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42885291174449913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.475276027336442, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6844419599738476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.838077731825832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9481581375154415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.154472443653968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8859968172355517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13441427785006765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9533400969631285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3936440831088476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.6327759367286037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7645769020225457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19610522448596568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9684500647204257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4631086837126002, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6844419599738476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.761349318464989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2407522629379732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.956511453216909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0724261973302345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4619867977816307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.475276027336442, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3215100045684434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8642997039465214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09799829510262881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.277061984551866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.342743883313591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1941030134414785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.992875495474891, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5941626814438055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13016824958306888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.475276027336442, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.779855533809584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6844419599738476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.348357567398768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5285488869976318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7617393913572688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.142625455782583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4804228122148633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.8194385220466884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.155017762902972, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49281640176396563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2275913719548754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5534520777417424, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 20
    created: 0
    members: [10000, 10002, 10003, 10004, 10008, 10009, 10010, 10011, 10012, 10015, 10016]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.478087714790837, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9646474610748317, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.4835518145682958, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.02016969412148706, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3782976384105088, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.019541350241365496, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.275895845878607, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.013998290124401735, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.937222524146344, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.978069385687803, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.268147471300595, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.13274858385937438, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 151
    best_fitness: 10
    last_improved: 88
    created: 82
    members: [10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033]
    representative:
      id: 9933
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.079663742406537, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2577559499509454, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6606809176802984, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.25340167956120374, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -5.186706841006586, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6977221440177541, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.696177252870162, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3006316054929509, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.125088167922165, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2249391398254041, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 157
    best_fitness: 10
    last_improved: 88
    created: 85
    members: [10035, 10036, 10037, 10038, 10039, 10040, 10041, 10043, 10044, 10045, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10065, 10066]
    representative:
      id: 9969
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.8098089978138576, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.48569380745534124, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6616207321546216, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9383566118777137, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.655836921910603, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.678795418234056, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1469175227778425, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9929898096365188, enabled: true}
  - id: 181
    best_fitness: 9.487840415719205
    last_improved: 98
    created: 93
    members: [10034, 10042, 10046, 10054, 10055, 10056]
    representative:
      id: 9953
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.291776800210018, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8488617693357663, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.065668266690328, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.257090738382147, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.72264151993036, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.5979797363785195, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7712895036444543, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.1520002186053524, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.49881124957907064, enabled: true}
  - id: 183
    best_fitness: 10
    last_improved: 95
    created: 94
    members: [10005, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7173497514854743, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7728098105409167, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6537829686059157, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.122355407603818, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5093709424746934, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.15729892307355509, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.145710667707548, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.5765674269534915, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.9094474454812764, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5747552215439946, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3225086035476348, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.105107634524443, enabled: true}
  - id: 184
    best_fitness: 10
    last_improved: 96
    created: 94
    members: [10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088]
    representative:
      id: 9989
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2163155079383126, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.36353998809813814, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7066818508296797, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.32268088379210547, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1529188148630303, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3768950777071126, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4134215593958756, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.48423665316257714, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8529313262713519, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9825091083750892, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5818866117524495, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.1322959861966675, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5229160080328918, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.7830865221747008, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8551510075960682, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7520483578794108, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6987147681507904, enabled: true}
  - id: 193
    best_fitness: 7.828443936852725
    last_improved: 99
    created: 97
    members: [10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9997
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.0545568256257556, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.6844419599738476, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8859968172355517, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5306154096322513, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7645769020225457, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.277835495473145, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5586462426603627, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5385126945380837, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7992571147187837, enabled: true}
  - id: 197
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10001, 10006, 10014]
    representative:
      id: 10001
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.3058843276704923, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2555544382646748, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.46707336594850446, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0063648935046245, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8667970747506573, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 198
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10007, 10013]
    representative:
      id: 10007
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.5023662158275415, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5506591734996993, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.14089456322299987, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9663284513530233, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8742034086419299, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.147732543545203, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5024077574052004, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.558573111724943, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6079617115801632, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4678810974471569, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.521093072183436, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6752562894832326, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1321022720259952, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3619726174639923, enabled: true}
  - id: 199
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10064]
    representative:
      id: 10064
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2684121947249554, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6571294488297728, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6864704104080244, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6033965487914577, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.49337151889228625, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.890511064090891, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4159716606486286, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5961621603892553, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
champion:
  fitness: 10
  generation: 20
  genome:
    id: 2019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7625021664554743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3639663222242833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30907474595034906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1714702237094627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2995259999211917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5501033366987219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4139740129609437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5089113933608198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2523107751757043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11310942717886796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25787438030340837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4557498263600212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3063236777016495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5248756354710642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.182537430528558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6709326340321746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6015706012610627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.028828556663967997, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2304738994352153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.398670246200381, enabled: true}
history:
  - [0, 4.234989716942021, 0.17034385872408575, 0.7575190326767167, 0, 22, 4, 6, 20, 0]
  - [1, 4.234989716942021, 0.1554905842188121, 0.7135587545220862, 0, 136, 4, 6, 20, 0]
  - [2, 7.827211550133564, 0.15908942586948435, 0.9112372828169166, 0, 267, 8, 6, 20, 0]
  - [3, 7.827211550133564, 0.13443951304478177, 0.8271157146020148, 0, 300, 11, 6, 20, 0]
  - [4, 8.009208831956085, 0.4473851346790328, 1.493164654008055, 0, 445, 6, 6, 20, 0]
  - [5, 8.009208831956085, 0.45332889397803666, 1.3722857136723985, 0, 500, 4, 6, 20, 0]
  - [6, 8.009208831956085, 0.5288352610927225, 1.2979376124165607, 0, 614, 2, 6, 20, 0]
  - [7, 8.009208831956085, 0.4394639623516162, 1.2202329428104388, 0, 700, 4, 6, 20, 0]
  - [8, 8.009208831956085, 0.3517122130016984, 1.1198678465702407, 0, 800, 6, 6, 20, 0]
  - [9, 8.009208831956085, 0.21860560585005925, 0.9629529738995964, 0, 900, 3, 6, 20, 0]
  - [10, 8.009208831956085, 0.5551525199135587, 1.1890073935742371, 0, 1000, 6, 6, 20, 0]
  - [11, 8.009208831956085, 0.392023631158053, 1.20312982461069, 0, 1100, 3, 6, 20.01, 0.01]
  - [12, 8.608318368858571, 0.7518419793497624, 1.710882072699932, 0, 1266, 5, 6, 20, 0]
  - [13, 8.608318368858571, 1.2388453867844973, 2.0020519397685774, 0, 1317, 6, 6, 20, 0]
  - [14, 8.608318368858571, 1.2122545977675365, 1.8697636327004286, 0, 1400, 5, 6, 20, 0]
  - [15, 9.627467851854886, 0.8068585508024241, 1.7801861644544588, 0, 1547, 4, 6, 20, 0]
  - [16, 9.627467851854886, 0.8453002652215492, 1.8046774392313372, 0, 1600, 5, 6, 20, 0]
  - [17, 9.627467851854886, 0.8584415175443958, 1.771050398897227, 0, 1700, 4, 6, 20.01, 0.01]
  - [18, 9.627467851854886, 0.9719336609509329, 2.0249703406844066, 0, 1800, 6, 6, 20, 0]
  - [19, 9.977074572941886, 1.06579262665091, 2.300791386644436, 0, 1911, 5, 6, 20, 0]
  - [20, 10, 1.177736708361087, 2.5052223225209485, 0, 2019, 4, 6, 20, 0]
  - [21, 10, 0.9898277729137631, 2.0617531598295398, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 0.9409167857013067, 2.1664703413981017, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.5589485374244056, 2.731570402350816, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 1.1188696905952318, 2.58833845516943, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 2.318948395416443, 3.4674212409896303, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 1.6294084996293834, 3.0252183338922283, 0, 2600, 11, 6, 20, 0]
  - [27, 10, 2.212085665743677, 3.5079609741237014, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 2.1485047869043794, 3.457455666276615, 0, 2805, 6, 6, 20, 0]
  - [29, 10, 2.656119563192316, 3.9193334793094956, 0, 2900, 6, 6, 20.01, 0.01]
  - [30, 10, 2.0228650282091154, 3.4429254216245972, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 2.105204390018794, 3.535537925762798, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 2.2135999313520425, 3.460542741058109, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 2.0122793396435683, 3.398343017336286, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 1.401224919987242, 2.8249635545306657, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 1.8713650964783581, 3.257820899358052, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.9163741723070111, 3.3357878619895134, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.9582928071912877, 3.047841734300755, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 1.7145349507021832, 3.16559209131281, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 2.508716637450152, 3.5077412245062, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 2.032391441645263, 3.4459785684477566, 0, 4000, 5, 6, 20, 0]
  - [41, 10, 1.5976531325635208, 3.0894652275440997, 0, 4100, 3, 6, 20, 0]
  - [42, 10, 1.5328250909812475, 2.8103107804765295, 0, 4200, 3, 6, 20, 0]
  - [43, 10, 2.036410583879924, 3.256267938148021, 0, 4300, 4, 6, 20, 0]
  - [44, 10, 1.4702155457607342, 2.690430629131006, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 2.270013413197105, 3.2807220150460243, 0, 4500, 7, 6, 20.01, 0.01]
  - [46, 10, 2.0581896808368265, 3.0209946398637344, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 1.792215500229504, 2.935831098899912, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 2.4392552237685696, 3.438278475336252, 0, 4800, 7, 6, 20, 0]
  - [49, 10, 2.667567796167528, 3.6175050595525753, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.9521538771331044, 3.2166081684810144, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 1.8425874540868852, 2.979880437185082, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 2.3491854489385875, 3.439412162727495, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 2.5330505418323, 3.5705890041131148, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 2.567329714213223, 3.4220172042275045, 0, 5400, 11, 6, 20, 0]
  - [55, 10, 2.60468998666233, 3.3579808027334157, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 2.681821887905128, 3.611284427068814, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 2.153333527138626, 3.3055483117312785, 0, 5700, 11, 6, 20, 0]
  - [58, 10, 1.501368811629669, 2.8964720482742496, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 1.4613709589261188, 2.8852274047411277, 0, 5900, 9, 6, 20, 0]
  - [60, 10, 2.504594132052958, 3.3696080086371345, 0, 6000, 12, 6, 20, 0]
  - [61, 10, 2.4924502847921106, 3.605602913280556, 0, 6100, 12, 6, 20, 0]
  - [62, 10, 2.239196116506569, 3.3376581233273686, 0, 6200, 12, 6, 20, 0]
  - [63, 10, 2.101600511456863, 3.23964515942007, 0, 6308, 12, 6, 20, 0]
  - [64, 10, 2.477601943885196, 3.4890310993687477, 0, 6400, 11, 6, 20, 0]
  - [65, 10, 2.454434369533763, 3.3316806168337028, 0, 6500, 13, 6, 20, 0]
  - [66, 10, 2.6597876277541945, 3.4295956707971373, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 2.607763272303248, 3.449460684868345, 0, 6700, 12, 6, 20, 0]
  - [68, 10, 2.982866083612292, 3.8306156851487536, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 2.9991299848924986, 3.84118846556907, 0, 6900, 12, 6, 20, 0]
  - [70, 10, 3.3151043039320753, 4.003047049964148, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 3.2338292992254547, 3.744676583547986, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 2.5990809799748202, 3.6184060375189597, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 2.2773894895933924, 3.4576123990717256, 0, 7300, 5, 6, 20, 0]
  - [74, 10, 2.5465705155642273, 3.5661649968072475, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 2.362975341915037, 3.3355499426485316, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 2.4307094339874045, 3.739418294783882, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 2.1529289375637775, 3.5345654677535734, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.7226413964776064, 3.0415241698490814, 0, 7800, 4, 6, 20, 0]
  - [79, 10, 2.7295005012926, 3.722267046903419, 0, 7900, 4, 6, 20.01, 0.01]
  - [80, 10, 2.0011843015234105, 3.3344171263684577, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 2.393036868400733, 3.4034267076002758, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 2.8243043870895512, 3.7228975392879615, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 2.640513466416268, 3.31538386977844, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 3.3111453196220237, 3.8819113266528715, 0, 8400, 4, 6, 20, 0]
  - [85, 10, 2.9548039999794447, 3.774253632169361, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 2.744505753492999, 3.5983337382480642, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 2.9137651311118593, 3.7759830535345453, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 2.303727036196574, 3.5316528947908905, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.930371170730021, 3.9800025472318827, 0, 8900, 12, 6, 20, 0]
  - [90, 10, 3.0936030901484406, 3.944587200802419, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.9624694057371606, 3.507956449572847, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 2.390900279081742, 3.569137985539309, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 2.326735173363079, 3.3107702944487345, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 2.5364016944591175, 3.3054152107150783, 0, 9400, 14, 6, 20, 0]
  - [95, 10, 3.033977231416175, 3.7889145449137174, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 2.3900040748150615, 3.778856308026001, 0, 9600, 11, 6, 20, 0]
  - [97, 10, 3.40390107182908, 3.9895287342845567, 0, 9702, 8, 6, 20, 0]
  - [98, 10, 2.688798335524277, 3.824236370848861, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 3.5626312448119997, 3.977315928478472, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 7e9f946870624f0e
