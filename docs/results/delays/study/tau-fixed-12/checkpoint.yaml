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

rng: 2451758757452407588 14534347248266757309 1191863759325109120 1204735252401422653 3422395296026670436 7474162744100302505 16586310948058782836 859515761462905514 5512223150498601454 10212540148843280648 4521439761877391108 7040558448041216284 8280865216940486403 4028261283101311744 2388258107654215197 14310771652167857501 4172727906222698345 16350726155558259150 14247922191529061674 14894153404105427360 18351382570775465627 5497727669546727431 12995448479227609526 17992845777669421378 4085046227854882951 16393910843912582251 7921596756308355437 3643493927278000271 15164207488717933833 2105870615710864156 15120871518688720478 359855499659059868 13624483845990092537 5780566623608899501 5921227563642388788 8135166128809679061 16039845909157391693 13788520449294543501 4677895450312652570 12630841775074234719 13663134634513631769 4167930558254360953 4670666278303179500 13530454121828665822 11945269396830273702 7812973415903743035 1924626190745068361 1654284176177885520 453964349402631706 11688370789804377139 18300155125684462344 1925231999901931769 7352355779951761499 2521140469739547773 12887313245841014261 2849181316658926230 1750876763682952097 7678065200421681146 10228977504477797814 3248880927476453488 3174163435882850074 2748680864912314270 17546200744214736582 14433182136772103071 16223891880305817004 16279886951731504166 14956454474293336179 14154789394640718773 3360967884918664036 6796613896761424320 12356267022853409085 2072941479992735287 16793755283223879048 10214200912806065866 6235622099693178075 10034902276877833770 15363784037899532048 12219733154643562684 1389471189176105455 9969721759276488815 11620484325043777537 6190417729913945115 7689212308633989861 5562000023656904495 7180566549663098945 17682822792829937718 7536755499116393041 17319021977187823114 9891475617690120855 12406165088088524440 1180982245702502844 8277619332058513262 3717948604540895554 8939203647772481315 10029615993618965427 994050704725742453 4962386085731571478 9585930663443329410 141964299779274021 6390682396676648221 1579895816242728618 1898359442807259020 8738566959296850603 6698271700122488185 11162571842935437076 3962387669800368967 4980876803320696289 1818891904540849756 11973870016889822486 14069624054827141081 5436388187624244640 4410435264005797703 13941535044203402644 4795905407493740791 1169372850027169849 8709265402167955694 13168077902962031612 7957228547690881051 14149767177034666036 12161350174585425933 16591730426149789387 2790396055255446027 15970651904744353935 8969010409904468022 9923937094208095388 10929183236386950697 11184557515625891345 5697939586667878032 4961934623260291267 4532025994068725158 845227736155828501 10689739226878445014 1202925396375857665 10184467154135795864 10407290413188367375 11459828558641614792 9175013035598580784 9997250426992341228 9248731217754225778 8843695250962446504 12072051591662723729 5587617777254780954 654190657342810654 16523601348150433189 9707633496111332185 669283092875243736 18223060416845472599 4162263405785075000 15072686255450944269 14218922670127633356 15598482890542797705 13914210376092544742 15647071581360973895 11502350729012074271 16011784325062103915 9813552963990097419 10807581899570202512 8592487420339884580 8016915317691407032 4435767488400742160 11597434985550065627 12545318307017099492 118276773568361866 14574435738279594593 702258072436930613 8920641773379553925 7073933887902715364 8897703634342292957 9508348857444304825 12359385499522919816 1553600591635032639 16049352500434254004 18122572792238153228 11976730488152809420 11657533275816722625 9200031871500145012 17521333207216021460 3635064643910503201 5144378234604369680 3041592560572680320 7556055404995035914 7632820259908891402 16233792012338881366 893749671291748651 13442423888925783112 3568362183207172016 4645867319312174176 18375690577888798392 11514355425003630221 12332581319870715589 2281136013887724206 10204892827652127859 15763064958314741342 4025163945250262322 556067933591799965 12981003910682654378 14243867147747782779 5285449661173594443 17065500019440579159 6187885227753154466 5593032452959024585 7146998578912026424 2114104613286102357 7987420653878971331 10152994256613910965 17394484735377168575 16873789873217174543 11540727850276009486 18262542773907114262 5348752850368588000 11091129437110013742 17616781484975879062 13313766346770898082 10639507244209777379 16264976772680594186 318427642244507747 15917909059882977114 13110235794885933201 552331706415985130 14826380456235798314 8707146365381457194 10866328074908514537 15431446997998986564 2020367542885489828 5727492464232912710 7215930106950868610 5845022706368382391 5576458004610443628 7511236324004263358 2626623319728843631 6821130335604741271 17114521751258326774 8776342218299648046 9340753191135807131 14800003292441280053 12518398074412300520 6535325844962363438 13312806976124728743 18256193782689939587 4451495634652822161 9868840683407652957 2411823452957386165 12489877763981438674 12158939134145065060 1801871298232633318 18034260302905744596 5152896766275855252 934643738897976574 10467394474133640965 18147276742602914552 2080889390358030453 7668263830706086922 14530953671136490606 15140838298049215498 2145983181442406266 18435397775838576410 6928517683163929216 15712454884195225105 16969078214102514506 1827355979847631909 10047596466111587497 10259248153088255971 13499754725176264485 1573556240029926341 7478253991440931707 7508798577401642010 8853659426877321365 14103982133868825431 2913801146835914020 9410625411811105453 6663393027902377997 16921856823819972765 122410099987794137 73405435161515741 51309438378223005 18430375017283510313 308854153438600548 655135928457899270 6421257283215525445 17549066519793045934 5191010170599133275 5025766407635102046 11526915653148805394 13305181278118059599 17314764280794011700 5530311223093024206 11669448535025931734 2198420460527697301 11989210730398880848 6293696543506044795 3983728547916601978 1722127978010443697 88341032064058786 11320739829349308458 2624113187881021023 10866994378945325549 549815267050655909 6290256928504995489 1590949098834553392 9941779724058394844 3578981756932385387 10653544172929577455 9444573955925874945 2880653645342175358 6734671144371713468 11169331145973297423 10894527853294925303 4251148942795238091 3720903505185049139 9822190302059261204 14968930969654574055 14766846494970429337 233
next_genome_id: 10100
next_species_id: 198
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 14, 30], [9, 7, 21], [10, 7, 23], [11, 6, 25], [12, 6, 27], [13, 5, 29], [14, 6, 31]]
  splits: [[0, 6, 12], [1, 5, 13], [1, 7, 10], [3, 6, 11], [3, 7, 9], [4, 6, 14]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.849697655120287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410059048450016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6938049951223366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6327438540967633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1395578382751457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47343826986788085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.757273002828015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.335729411015137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3771357330044687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0999004575226683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13406308894998942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13445635303241948, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0509961874118075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1980777305465718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.904683557842916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08495798343675443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.29434488633665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8841845325853606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9365668199193626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4832016187321607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1526450115734073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.655909970925935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1641987417077342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5577068009250001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46889122246751314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6286249752467852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18880580282250914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7963918494689963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7405914040630184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7695441216980745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.338719001149415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.026828509285321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0884352598835223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410059048450016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5515948010744307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43611190486438844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6938049951223366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8874554097193907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2641629620366857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876681662968843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.208506561229371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5526437871975787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1980777305465718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.3814533927495685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4583427150922892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6455336094186492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8933397289173329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9844820464754207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032457892112597087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7681190929542092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.668126035189412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.107551179377284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876681662968843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03891309011621419, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07103690697390148, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1980777305465718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6822433018366186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1782653745041069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8886712150184877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7307299802537863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0854687405592676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9392386623110682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1641987417077342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06500399925399222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07103690697390148, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4581048931832361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1980777305465718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5926881947923786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3873658325405652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04680870719715147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12468056723973225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.919422497490412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8972546081070559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.185909150670527, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9392386623110682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.136394666651182, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7889469377034491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.417582104254467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1395578382751457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18880580282250914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.757273002828015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.335729411015137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2121905607409078, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3771357330044687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9197751899502429, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13445635303241948, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0876671357331168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4886121006340343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6822433018366186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0688924463241283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9254489098474623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.551496636300439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.668126035189412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2129902503392258, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8078703386257624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.69604956680159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.849697655120287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410059048450016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9214330709622827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8640457796113488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.849697655120287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4361900278611186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5693919156700038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7997282659842961, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0854687405592676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.754757883292223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8446500953366041, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5416275768058442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03841778329112128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04157875168883762, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.338719001149415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1395578382751457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18880580282250914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4832016187321607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.757273002828015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.335729411015137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2547570482948904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6997164659910884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8078703386257624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1003331192182464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13445635303241948, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19647878159307497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6327438540967633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.269710350025025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6822433018366186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18880580282250914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4867924537590304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6885621901082635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9392386623110682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1641987417077342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21267835676138014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13445635303241948, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6246620063080358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5289413835393508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1395578382751457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24503308064544654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.7996325912746696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.249473072798152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3771357330044687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.10938644142882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3979416788057106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13445635303241948, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48091144615964854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4063027347484624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1454192754456445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6822433018366186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5693919156700038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4354249744887929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.551496636300439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8324755948974008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1142327647074173, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9392386623110682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1641987417077342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21267835676138014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07103690697390148, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2438467231383137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.338719001149415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6822433018366186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4033635106585195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29863069994755265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18401971531011146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.551496636300439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0854687405592676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1375124918835344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3031075193250331, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.668126035189412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.759201186465325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6930058606008684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6458945129696387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07103690697390148, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.849697655120287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04744635036872602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4394628902427993, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410059048450016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3831272918533932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6938049951223366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5639634206975899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28446067781311557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6400384073627334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11146038550915283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27291953317459045, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39555420215502457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6258531742304398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.338719001149415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1966599438075383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8933397289173329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8223795283515062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9650246612593425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.757273002828015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3231654695401127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4620558311098217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876681662968843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31406614729850046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10109784593697368, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2347159569763475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5192071609309405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.338719001149415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7760789415773968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26794128331329814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8933397289173329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4832016187321607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3276883466348433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1341023983105085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.754495934348933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.668126035189412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5460201328756065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2348258371588927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0876681662968843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8078703386257624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5556242910621747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.209657063258726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5663819751639216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19014786337206413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.23012287314964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5388916725336919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3807082517471697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.776716103368921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3232587446634316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06196566440953141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.951294408833475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4911649596003167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09756244318238816, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3507367133512247, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7011447166692162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.103532837927024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09068160686864701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5051683621125027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2244570433900321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7720654979303733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6034050871169447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7729041182653926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0943571432001329, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.209657063258726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6866208219367618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.199377473694991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5865786844529546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.307831454228889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.790084536593139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31223791904112497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6770916772716233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8463035184682735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21638252547024062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.420243799023592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3232587446634316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4911649596003167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11857159018532404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3507367133512247, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.23012287314964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5378922794462525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21638252547024062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.776716103368921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3232587446634316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5051683621125027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28915225199709504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7594150337696162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7508402587954353, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27176406042601053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6034050871169447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7769233416073509, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4293539925758136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05094704756808521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6564029480959526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.36436239471576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.914321324260258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18006950843156294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5865786844529546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1611087811454705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6034050871169447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6770916772716233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8936651721730122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.919921485913965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2018462828611738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9619113733219666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8305781769037783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.870951124678344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09068160686864701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.039665127726248084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18006950843156294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.485796748063635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7548766009955841, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.109444298721728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6034050871169447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8936651721730122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.665645881792461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10075299553325023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2616923590589131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.246784670348566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.914321324260258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6842505490816693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.512125683374745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.340732950446077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5865786844529546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04428527477103329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31223791904112497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2583256575063264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0228750723186555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8698083722896605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.133015325734902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.914321324260258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9653666269993262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06311860328887242, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5865786844529546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7720654979303733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6034050871169447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8936651721730122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7969333132445453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.209657063258726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.145171209101652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1412712967262664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26035449179278686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19014786337206413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5448991773970278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4908017457502658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.068405044576886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25000622541812656, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.665645881792461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6339662788126698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4926053378903066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.133015325734902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.914321324260258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45262738358402893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17354408254270356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1077882685265887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16639296948361715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31223791904112497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7410464137227946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3051271488646914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3050271113118916, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4230416979656373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6339662788126698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4703962362482821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.133015325734902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3544923820145693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.914321324260258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23550637230832722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3511188549215358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5865786844529546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6112561608714887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17725915157147032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.055603615909995324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8948847241866472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2691267282435075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614171093072629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9045005250466337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.209657063258726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.260938222861142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.914321324260258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5663819751639216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.481705292292493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46646139116169827, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3006003812836321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3051271488646914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.665645881792461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5388916725336919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5550176837135593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.776716103368921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7101127176255253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2642304531823365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9668245972973517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27467902071670447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0654867347457477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18847927240340412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31223791904112497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6770916772716233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5219978001660712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05094704756808521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783060986642949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.36436239471576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19949102235163463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45805532549153716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06196566440953141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4247528405196521, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7720654979303733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.109444298721728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16794343879237872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6034050871169447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.23012287314964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15294867398270107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7530777956117447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.776716103368921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.399213179512341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3028950751236632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34676477955440094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06196566440953141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20577975044893348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.493435944563271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16124504972566645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4911649596003167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6770916772716233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0650684384348188, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2713174719201035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.0614755189793765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2249835713922528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.210767519341542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39328580000011154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.638034881983709, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19014786337206413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.646487411429933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1384686010614558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2840232454107752, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5388738188626878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.848510691599567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.198066177438283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2405695298900588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.252184980837013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8999211825801553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6255620581969585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49598306940161585, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0908868443125543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.6042428058813885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9003390117503701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4401582485541273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.430035905854041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2366925518553311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.569590502414544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.399385893052225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.023428649119203726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7993948161731088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4032329611782028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1682591822632584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3989988203385488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1803506535597228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6048523943975288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.665768778831259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05944877844892005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9095815867718062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7124005548559396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9226777203049369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9672655371641143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2311983614224542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7605532542341539, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5672969758621742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0837070923847048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.707087370679623, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.915010296787534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0280153217115657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5215113400262263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.21520278000997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2837041767238019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9003390117503701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0431945606189723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4929112298482474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0196388857735745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9876818135091856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.789028488123923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.399385893052225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4555636667641706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.990746949735386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37675346772567386, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1504720545048659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6755023162493383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.541344711454476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1540784213382144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9003390117503701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1745370760021956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.151784045327094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.603849053884727, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4032329611782028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6255620581969585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49598306940161585, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8329521545374676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0280153217115657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2937032341667872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2837041767238019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6918613030047963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7037085381629334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2366925518553311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.874164593833565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5079486735933043, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4555636667641706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.051727537071158736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.047537299931956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.707087370679623, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7338385038968102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9307758720798414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20694259608748994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.665768778831259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0900351683539462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0915331142930091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1618329028884593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3572761919082255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4094538997717367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.50156042952696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4555636667641706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.262679180088842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9789789256070893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8106909687864643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.72218858335625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.238125521892509, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.565414448283721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3681828727414374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2366925518553311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9672655371641143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.023428649119203726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7122695507845311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.707087370679623, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.915010296787534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0280153217115657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2837041767238019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9003390117503701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1775319385427574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2912514158158366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8439528380405136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2867667320713645, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4229708073812696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49598306940161585, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17539794866320513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.436742350297777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3124270434619807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37717937039144916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.020099912634281028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4441241269088767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.850150759350878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39549143015161314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.339237115847745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.708910255489703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4555636667641706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4032329611782028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705749817502391, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.764098883619456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.665768778831259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05944877844892005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.281825461952188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41707704108952637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2366925518553311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.346930864104957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.902263318305962, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705749817502391, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.436742350297777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.990947686101997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12329539000223938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.665768778831259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0361127416657694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9095815867718062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.850150759350878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39549143015161314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.113499905595718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3226532217172546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.359575261897131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.346930864104957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0331091100357164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1123626563434497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5115122515852306, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5047870688631555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.259830677663475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2837041767238019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7479781084394774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2366925518553311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.956617417585982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4826035714118966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21446641244230571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4555636667641706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7122695507845311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2063000283897325, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37587990615662026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.990947686101997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4735909442744306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.647924179234175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17979729398772326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9095815867718062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4658283910800485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5581700110610013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2400773209192335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5084107247128127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.346930864104957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8629057522792112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4601248713980215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8829927837174003, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3989988203385488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.72218858335625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.259830677663475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03639956240666453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5859045111005055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13651726315797036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.639235939215156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6385894221656487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.356276679390706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.17221134735859, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.023428649119203726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7122695507845311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7319145242150675, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3989988203385488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35646379300979847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.848510691599567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.198066177438283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.29755896137749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2366925518553311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7882415910351603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.252184980837013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3528601136916143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.023428649119203726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7122695507845311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.707087370679623, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5388738188626878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2304217369622363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.259830677663475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36586420833618694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37546885042256645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.58687417526414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8642872521642417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5077591623321431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.252184980837013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6185259567357355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.023428649119203726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7122695507845311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1645027990118806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49598306940161585, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7255929902281072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.848510691599567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.390770677344773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.522836995755545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01144372373660063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5590977780269708, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3195027431812192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.252184980837013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1366528780223839, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15232456101829805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2000084973532363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49598306940161585, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6641901076152741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0280153217115657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6645619412105217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13153542474840813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9003390117503701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9760475628693916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.041581918447441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4334683694693724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4166399855244414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0186513885812378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.735363137367282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.133819435617867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9250819306571774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4555636667641706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4032329611782028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2712010693240654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.245349676302365, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6750444375416987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.722814649719834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.506948315910889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9577000813695569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8652758295196439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6725088218762026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.170183814520859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4331911164979634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5332378694726744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.722814649719834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.802353168095848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.661489225528507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16623161501287043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3709150242370898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6610710527489894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6324497292333613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4053479699621145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1644648926468124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1598233160579352, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.591402266189784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.720136369921076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22530937652734168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3373073803934323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5372606257779757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.702925190242019, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4331911164979634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19419020223721617, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7654054087780905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9011163709545276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.720136369921076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5172908147885367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.951499751657863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4977159542661845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7811630157532172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4563064470101046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7820546578568965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.170183814520859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4331911164979634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8485490821592142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.722814649719834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.720136369921076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17203065137676865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.718193221430879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9121739004697957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7820546578568965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.170183814520859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8816155277621027, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.445957207468202, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5320311721327363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.720136369921076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4977159542661845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.631501804502172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1309384356831162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.824321226179567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8408505379891471, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.3171720112216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6394340007754995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.377250732721912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17758308474684265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8849125853803819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.722814649719834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.720136369921076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4977159542661845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.898541688781462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051399203605127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8219932163820436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.862092828881618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7820546578568965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1062310594783864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31526416493224435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4331911164979634, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11429693128901802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.220906945929971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6953783377414515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9729704285913228, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39041668610710856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5532303152098244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6585692309803948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8990867740458273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5975774842272537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017148310136447797, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9207116332340692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3466399379018431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.213742209457893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.330730647083336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4114285060045795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6044854196307344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3293305662139555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.518041540052898, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.263961328055883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30480635522427063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.3479605881866656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5687193411881506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4170572581424747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6471761791490134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6593828116514484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4400207483663896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.947752544883084, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17828363834413152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.135175248489844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.417756110382838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.034834359352606564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9144008627852553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.049496003142573075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1149094822434207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17310134627889628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.189157452236879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5694893412792557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.358404676522753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2597499843480906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7017795000849065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2617722598306076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3303101445218608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0907226042387238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5808952489106745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1117537147007348, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31227707732876053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0029785568662779316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6516002235276286, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21375329971247597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10760968260765313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6091136286355356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4094468483067357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4220309774308868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.144553584123404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8627131442407536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5886075258720727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 5.2037438926340425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9535288460837507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.529838169960535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.213398210638848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5195147400267737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2761331234143976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5522117254161489, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1160836444418187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.875880853026817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02063776743232723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6971210080373471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5490742904302177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8711045004321878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3278097429130893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.642807348460673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18518634784697763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.353363028041893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2488285213441594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9740300797588798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0062547259679976985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1361576973417311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2916047669343742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9881474765707499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1657662860863316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3270272655351205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5525268866459203, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24314144287036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3338154369647097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2357374658449927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27689176301138496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4070411952924362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2695649045468071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9330452164119325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30029549323919785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.912943300278637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7782685265566749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.031949803465552096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3788275708059726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.413353408221556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17928838323645757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05644338118192074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9416824957289793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.106724162905143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10187658632319718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9014451556890777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3030341319000558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29308123796696517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.158004552517968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.35971024883803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7020173919675474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6543054224249139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5026223009451956, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42571266215729725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23060954890865382, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5330849332668857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4878944006814536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6652346484587994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7188584825023432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.258520412738582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6358415123147036, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3000441563269804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3054660645771462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.009626228377186546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8939734449821186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.782128366084909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6752786375012758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.68162820436609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1028499342085708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0431013232425228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2440706398911905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.006311590520409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1363340342792572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7132132756630631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6461619832749685, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7623879610353261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0113718461739245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.43653297063239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28182009247395445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2576290611010491, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9105838349325458, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.233332690151864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.470723699015938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0994485526241173, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24365888697008453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.102165208214164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9699382332688853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7399919480708521, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5392108990228772, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.366613104742076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6182098202718559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.00471861086453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3768558591166802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.544613650548864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7037289782179559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.332541107548134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9406147985450426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16307607670088442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.857026137060858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9935682595731449, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.769719783008282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38472591347255514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8866940379211312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12284510157713768, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3728809968391598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5134308687985532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2752143208796668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3887106399622332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4511676438437044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10047987044000811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1711696123254645, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.245731239933833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.24701426481636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.251714777308977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.324333729234691, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9610656354655593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12337535974005827, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5406771351359906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.564506623329444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804683102614973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6018681214490774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.007961921384348869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28284086477504183, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5515418145869289, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.568657302821405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8684533002402527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.922992287688713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18937835810242043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.525251583315806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.317732898887098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.8011750337977235, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1003950644347378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.136328040454316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6487341612516442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4540247878409156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2347435579982109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0594261421164868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32917168063320323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.989076526003596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4186019109501323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5466187045722812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.702816211235358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7752787027392025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0821650264851509, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4205608791468736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08526673015635039, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42257974219020866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47925453285342495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.891518803456128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.470162586038796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.056018110368897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.392241671016099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2628522183900286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16220249337671339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16351815607192544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5310842575943486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30386625882242924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.8340525237100413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.612352378257699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6138183465781524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5999462107447346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.532056248727979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3484689138340986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2106320974661093, enabled: true}
species:
  - id: 25
    best_fitness: 10
    last_improved: 27
    created: 22
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2574519147411519, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.1980777305465718, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2380608529928827, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.038097238079714, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.0165142055911, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6517914375933158, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1917849287510125, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.434517218894851, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3995419032199087, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.6435566832031814, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0854687405592676, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.27831963103497537, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0866449092071884, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.369671311648747, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.5059954997245732, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5497136288577722, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.4809749084144588, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7887746935869381, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.121673269949387, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.03821908821532988, enabled: true}
  - id: 152
    best_fitness: 10
    last_improved: 84
    created: 82
    members: [10040, 10046, 10047, 10054, 10055, 10056, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4720026023795417, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.21895333058411354, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.877260491011563, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6902502731743811, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.079804476545153, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.30624921091693125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.912750771900974, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5529642067188724, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.09715807038445701, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9816579263380898, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2726966543531024, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.14331081747568164, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2051709727757807, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.275154243127838, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.557433298769772, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.1282646430418235, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.14227697603617706, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9671113913757396, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1123626563434497, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8968603145634597, enabled: true}
  - id: 174
    best_fitness: 10
    last_improved: 92
    created: 91
    members: [10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.1723034175101894, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.17567477467177928, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6674182157073871, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.777171233180593, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.209657063258726, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.495692211815427, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3848061431770076, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9605088942760113, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5663819751639216, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.22328555103041853, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6066159427061943, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2660623923243706, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.19014786337206413, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.212618545910185, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.7719621179419693, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7098104790698305, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.18483597958379738, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2217376668305517, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.339621135601399, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2749402081490575, enabled: true}
  - id: 181
    best_fitness: 10
    last_improved: 96
    created: 94
    members: [10038, 10039, 10041, 10042, 10044, 10045, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9955
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.18003462315509752, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5388738188626878, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.438771601332259, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5153305482298873, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.661114799309317, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6971509596122675, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.760090632670245, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4437712379024703, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.39549143015161314, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1869455391896835, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.252184980837013, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.2518153398013103, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 5.045255131920143, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8999211825801553, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8654272658753552, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1721253649752312, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5728079953256275, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6705749817502391, enabled: true}
  - id: 193
    best_fitness: 1.7137031862703687
    last_improved: 99
    created: 98
    members: [10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.18425745183854414, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.722814649719834, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.720136369921076, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.84767393399633, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.003081349441952, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4977159542661845, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.3533638706408313, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7803389141404358, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6925446857344661, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5151893087863257, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.2780098073485817, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.8195537261794983, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.15582862523659, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2421263887099041, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.7617826821565976, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7820546578568965, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.170183814520859, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.34298171006021255, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4331911164979634, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7158925339671396, enabled: true}
  - id: 197
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10043]
    representative:
      id: 10043
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8329521545374676, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7490074031218011, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.0280153217115657, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.2937032341667872, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.975687840743017, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2837041767238019, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6918613030047963, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.12301121742939053, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.024678374248757715, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7037085381629334, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2366925518553311, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.492770551657978, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.945509258875563, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.793279206781165, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.874164593833565, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5079486735933043, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4555636667641706, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.051727537071158736, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.047537299931956, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.707087370679623, enabled: true}
champion:
  fitness: 10
  generation: 22
  genome:
    id: 2266
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.867452971736101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4778550641344999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11048448684983081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9281946438881252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0045417101837981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3009416893825097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9910873064432623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9244525133093381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9458200745221106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9742102524838085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6596329956501241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1315402165130124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16246785094525262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2254258886520544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9374041071742837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7449186352217344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4210734234593956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9942540891925478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.180345197838875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4583132595230033, enabled: true}
history:
  - [0, 3.0415918442928525, 0.037224093958179647, 0.30944042492250223, 0, 17, 4, 6, 20, 0]
  - [1, 3.0415918442928525, 0.030451481358778395, 0.3026311470307236, 0, 100, 5, 6, 20, 0]
  - [2, 6.00617751477228, 0.09595295433727037, 0.6679248321244713, 0, 227, 5, 6, 20, 0]
  - [3, 6.00617751477228, 0.1569565011438834, 0.8683724503715538, 0, 300, 2, 6, 20, 0]
  - [4, 6.00617751477228, 0.14215154338063754, 0.6935236828463994, 0, 400, 2, 6, 20, 0]
  - [5, 6.00617751477228, 0.186528815549393, 0.7547601702042828, 0, 500, 3, 6, 20, 0]
  - [6, 6.00617751477228, 0.15164331660468044, 0.7331095138789963, 0, 600, 3, 6, 20, 0]
  - [7, 6.00617751477228, 0.13680584214110778, 0.6997310736751101, 0, 700, 3, 6, 20.01, 0.01]
  - [8, 6.00617751477228, 0.16376155485427937, 0.7011645850642877, 0, 800, 3, 6, 20, 0]
  - [9, 6.00617751477228, 0.1785162140568496, 0.7844555971278754, 0, 900, 6, 6, 20, 0]
  - [10, 6.00617751477228, 0.2533997203664565, 0.9924475802923889, 0, 1000, 4, 6, 20, 0]
  - [11, 7.213397867022077, 0.3333351796816722, 1.3559627000091885, 0, 1147, 2, 6, 20, 0]
  - [12, 8.695965742546468, 0.3852202104829843, 1.5820390283122703, 0, 1210, 2, 6, 20, 0]
  - [13, 8.695965742546468, 0.22513896045341802, 1.1667233822984715, 0, 1300, 1, 6, 20, 0]
  - [14, 8.695965742546468, 0.2238726349791427, 1.1925686437189669, 0, 1400, 1, 6, 20, 0]
  - [15, 8.695965742546468, 0.0902615866305538, 0.865187994567564, 0, 1500, 4, 6, 20, 0]
  - [16, 8.750622197702729, 0.29826534783242026, 1.4320295134575651, 0, 1631, 2, 6, 20, 0]
  - [17, 8.750622197702729, 0.2521337288689002, 1.346025044972593, 0, 1700, 5, 6, 20.01, 0.01]
  - [18, 8.750622197702729, 0.3421013104912973, 1.4724200170549826, 0, 1800, 4, 6, 19.96, 0.02]
  - [19, 8.750622197702729, 0.38916280099939565, 1.1787982469513354, 0, 1900, 6, 6, 20, 0]
  - [20, 8.750622197702729, 0.5611060080010399, 1.5312715429625483, 0, 2019, 8, 6, 20, 0]
  - [21, 8.750622197702729, 1.1619311385915387, 2.3602529607102207, 0, 2100, 2, 6, 20, 0]
  - [22, 10, 1.0572110569075892, 2.1137499171818854, 0, 2266, 5, 6, 20, 0]
  - [23, 10, 1.6065305190223853, 2.8307855802664155, 0, 2300, 7, 6, 20.01, 0.01]
  - [24, 10, 1.3402062709048972, 2.2968651992849054, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 1.1134598226360601, 2.3071283286822193, 0, 2500, 10, 6, 20, 0]
  - [26, 10, 1.224376024199949, 2.261521623185879, 0, 2600, 9, 6, 20, 0]
  - [27, 10, 1.5114370235643417, 2.5234475676416204, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.734754972802272, 2.9758901494553958, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 2.252426830969386, 3.283029172273964, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 2.36057640988889, 3.5143950916232325, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.9285416394648707, 3.1220432547529215, 0, 3108, 7, 6, 20, 0]
  - [32, 10, 1.9999648070641396, 3.1519199904062503, 0, 3200, 5, 6, 20.01, 0.01]
  - [33, 10, 1.6833169415701148, 3.117762153926332, 0, 3302, 6, 6, 20, 0]
  - [34, 10, 2.847447791786329, 3.4095050918300647, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 2.1365367782961804, 3.3719040350499725, 0, 3512, 7, 6, 20, 0]
  - [36, 10, 2.4332456056499923, 3.316059786799858, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 1.8875154366678013, 3.16077655087455, 0, 3727, 6, 6, 20.02, 0.02]
  - [38, 10, 2.5484732008175333, 3.48880708451995, 0, 3818, 7, 6, 20.01, 0.01]
  - [39, 10, 2.0939272762325096, 3.3918162156343534, 0, 3910, 6, 6, 20, 0]
  - [40, 10, 2.7782428706732984, 3.634992461356143, 0, 4014, 8, 6, 20, 0]
  - [41, 10, 2.6257434271974267, 3.6267656795055077, 0, 4104, 10, 6, 20, 0]
  - [42, 10, 2.2007549385733993, 3.2846676231728518, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 3.6511701218885553, 3.9433599495354756, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 2.4281441078407533, 3.494811014902357, 0, 4445, 10, 6, 20, 0]
  - [45, 10, 3.5343806078695126, 4.135955614956713, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 3.01076831307447, 3.9882736287433107, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 3.0695314921167665, 4.22228717601953, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 3.604529968947995, 4.493290266657504, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 2.718618512678796, 4.030488573132422, 0, 4900, 12, 6, 20, 0]
  - [50, 10, 3.0097880830130377, 4.195002415387683, 0, 5002, 13, 6, 20.01, 0.01]
  - [51, 10, 3.702170361124429, 4.3581666021842205, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 3.228277680689636, 4.4084504582257065, 0, 5200, 8, 6, 20, 0]
  - [53, 10, 3.396909126145425, 4.43924498207919, 0, 5300, 10, 6, 20, 0]
  - [54, 10, 2.748261164915362, 4.141437818880976, 0, 5400, 10, 6, 20, 0]
  - [55, 10, 3.9070912930332, 4.603371479785225, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 3.6254812464717987, 4.458080993398975, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 3.320742397443742, 4.292937505695324, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 2.9682992165173716, 4.165584957810235, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 3.724522529830665, 4.391668252656143, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 3.733817171840102, 4.463939286109548, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 4.1298192959499485, 4.469922227084048, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 4.3657254978593985, 4.600247950214469, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 4.181087737253109, 4.528019341438799, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 3.1456795446661987, 4.31126599187523, 0, 6400, 5, 6, 20, 0]
  - [65, 10, 4.058157129475294, 4.525986915335118, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 3.6275042793842744, 4.394863857415394, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 3.3528744891336038, 4.3575588333212405, 0, 6700, 5, 6, 20, 0]
  - [68, 10, 4.099297441208185, 4.422896346848677, 0, 6800, 4, 6, 20, 0]
  - [69, 10, 2.875316890010638, 4.127777363597727, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.8562474782969565, 3.527504537848692, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 3.002993608619809, 4.019669315900184, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 3.9000582617310817, 4.189804548130452, 0, 7200, 8, 6, 20.01, 0.01]
  - [73, 10, 2.6643564871904966, 3.7110026640916196, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 2.9335908212709985, 3.698698198952851, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.2459461716995226, 3.3537844407781154, 0, 7500, 5, 6, 20.01, 0.01]
  - [76, 10, 2.4438001539175236, 3.6740036695545024, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 2.810890355415992, 3.7966398480783994, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 3.097075961683064, 4.015673247880413, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 2.3700995759679953, 3.6905469303891643, 0, 7900, 13, 6, 20, 0]
  - [80, 10, 2.932507298827375, 3.884310732471982, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 3.628323207520343, 4.166990755266636, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 3.2057125658938475, 4.083255349075547, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 3.26437379905407, 4.100675861559047, 0, 8300, 11, 6, 20, 0]
  - [84, 10, 3.131047049151249, 4.051471755731508, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 3.7111421066485484, 4.197940307992126, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 3.2297357770236768, 3.87800643528112, 0, 8600, 13, 6, 20.01, 0.01]
  - [87, 10, 2.537204442523751, 3.652821194486111, 0, 8700, 9, 6, 20.01, 0.01]
  - [88, 10, 3.093128698660874, 3.821074592418496, 0, 8800, 12, 6, 20, 0]
  - [89, 10, 3.657655986578051, 4.191639018299654, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 3.724974531569549, 4.227493962454734, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 4.19744972830353, 4.425273152022594, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 4.146637918022901, 4.362364927367992, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 3.98709336200049, 4.265425114889581, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 3.6430310422471974, 4.381513365530785, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 4.12461238733136, 4.429374842036438, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 3.982751965762676, 4.541681386679758, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 4.342551120409233, 4.390768640218672, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 3.6297694113354324, 4.319062017907052, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 4.116206660942913, 4.466651319889285, 0, 9900, 9, 6, 20, 0]
# checksum fnv1a64 19b9d664bd570fd8
