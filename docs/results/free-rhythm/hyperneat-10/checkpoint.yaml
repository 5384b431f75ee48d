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

rng: 14173983361053746476 5026900602733042772 2967678550722801068 345086994362714318 7589622007005460698 12595141085816286935 6557499888364167666 17173952181867814266 4464603522719216467 14473291949591466039 14641959606739717410 16634858726365778698 523630181618082034 3833493599244101288 14998328496795997141 5268764080366898405 6853943303733971607 3335474056818348101 10396611526507006219 117261261281017629 2327874783855715564 18190602070660352212 12344784836451291172 11733664204509097287 14891543413531535688 4413335547413842288 10275893671126888923 14365375789098648978 3191623934662907207 9046947688197270375 14620831948054713059 8422036942057393649 3525343864868507084 3094172430585594507 10314703401103218356 12922735624675133130 3317426375608364380 10893912009314986571 2583748564169439217 13346965697553282123 4473416641888982921 10497406079157337783 501548694820432070 7361481853276593581 7483625471453177883 17285209856698860396 10337420395042783737 13835260210773500832 14622554707559626155 2650449412823735084 7227467501043223636 4329035864632007484 6926001158300938037 11828734769860814158 4531747776571366830 13860221726556022109 4762053593758760752 7897780152435735580 18096706136157730395 17530383977504955055 8307991743821170452 9819222065831063699 4811238348531162613 22859545930205982 7924081280560308208 4193387386566084393 10940629940140869678 10301934505539384711 10527879508014578316 2198867522373742838 4145244606330092759 468021420896817487 8616332440262734776 3141143032200278971 14370761972621108808 8753501435003966777 13599169425093073233 1104142171719726692 2425816000292572449 5433259901371148416 5755332027906270488 12359441309837804363 6352154733733166531 16027631426732674620 3483738302576004029 8157027654343214709 14660580078493572602 6575245811423631856 9008743025451150888 1482454212706326780 7402039520853859784 10620773523566660904 9849338144667027 9444089545863697868 537895584094024312 16850103069263663518 9332273024893938936 9212692608913423307 4792706436824941965 8921421384303856711 2747141203066365600 688389287299296377 10054235226533033984 4628364288912651299 15885537285916145323 15592464759470517940 13445199754797033505 1385383781496691867 152718758050037768 8422712226856998919 836353128473316753 1797030200979039179 307104269921989305 17188977985070531061 8362393446891228354 8464077300172493000 16564420094764965593 5356421502920975926 8845866483503981820 16349854313914777635 16461438982000938384 7023179557289677971 12090113333176455060 12339459305558079138 16553412507262327241 4374400180460648795 17767088324109817192 7299126910955270135 8481006896724024210 14741809541774224783 10901162208105144147 5988757241217207315 9273275396098340970 1721151358184580430 16118308432854712950 16415392656808668936 5849571537197848245 2756181936639553553 8128081114830525327 10893885965599414124 12623073611531930496 6187330934231657057 4497258999044649325 10597566862580412682 9256723959671907634 1923036649819007522 2304912150828941800 14204383188478455613 17175154974753388332 9793581622627965235 4691972646859877616 5733226161629671205 15532610902404995674 6842076201969383415 14933714197609328273 9493462080320539416 8730965895528035554 3849875372653157720 10899952268542363011 7192808012844597745 2642611900639613578 15065981700545663446 1775580157499447195 1969854139463783125 15262454331279268834 17486882714739566220 16089869680322570953 15446236852991473449 16437003418980424019 10393108465948396986 17572481969265385371 1004427987643935180 12159544034176007598 9538496800634145386 7244084625055855687 2202456097515404313 9592926528786428216 3128485493668350571 7171059295640658756 16576716528188847748 7519089532203557321 13152059074839852923 8607565847503091673 13336746616669078918 9184884501436713604 1171654839493975134 7039616671085850886 322257347679791634 18406862757462618135 10335737598227457244 12746659079282505401 1433429783454678240 9717536195221178944 15058621657436227857 12887530674941222467 924884042256120932 12823031294536697141 15103435130044323610 17202254806432001866 1932322027810586971 917897294304672934 12524839137462356607 8620579727982896664 15586588755618212180 8250759652215621950 1788930340527483543 513259099045315339 5446394152124285132 9511307591407035703 13239787046292119487 8503951896012434422 7909880008521874107 12042886400987594162 12907358347148883660 5676948616003875769 5514424523058309282 13917513242624492419 4184784121132771584 15851253068517358767 16762930883431042005 8023607429170799434 8552545479121617875 8451034910967324976 8588484809096467122 13444645363101658616 9429560380885181766 4045562078404216813 15141099314898502377 12586162675774015515 15230877243572386717 9743081057956023463 18432061780755194224 7156204848528686971 9663732134517940053 10455259963593844640 16684087337729092707 7185973656792595477 5740487569134268099 10312301663108289670 12245741745483955785 13758169057384370304 12657438816746376803 6506759505231725842 1600792932492439984 10180834125647258008 4056213147213880550 15077561053339255533 4132064656441309451 5525328557729688758 13508349597146067623 11825817103820901766 10602712298270435033 15963660189342853557 17590066691184705810 12027012884650535175 10732102194798193312 7472540974758864925 14587686705955025794 12480440325814812325 2901254640591781523 13850753319502642881 9050490824056911966 3813376619015322057 9353021470404677112 852868906554896708 4979009424149316484 7009539160523703030 1977784483806637726 10918887024097183233 5228473410256015037 17729319048203946215 4366406113366173726 5260335047858976433 4515497624341125813 11910175051962011766 16893170183282040121 752140930471257417 6506158230816481249 2476860834992012724 16890515831178979525 8992060758460427122 8356928589919820258 11958561414558647609 6433025888985424818 14787496317294581996 9694518588873504957 8466712656649558139 7766945117597768539 12504887201555482818 9537677691341541472 4738083990968832454 2041917678685380317 3912053014584041054 14556125482226468416 683774668133107684 1975154733026100791 9805882160694819040 14956881086428092340 2796616707746391317 11707969201446285188 7371225363652763164 5380606067655766486 16811885524716075506 3831691936649390213 10905817414142273634 6560986609997027604 12575224535575376402 13222068932301293957 2226606347188654000 18336090451366444461 15310184893020751061 11219650443717540238 43
next_genome_id: 10100
next_species_id: 33
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 11, 18], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 9, 14], [4, 5, 4], [4, 6, 9], [4, 10, 16], [4, 12, 20], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 6, 17], [11, 5, 19], [12, 5, 21]]
  splits: [[1, 5, 11], [1, 6, 8], [3, 5, 7], [3, 6, 9], [4, 5, 12], [4, 6, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1221270235548822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6791665766142936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3761426530504006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7800518164883088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34243386603746995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05757686871597127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20317207860369957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4451197103269886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.87411995195298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7515522614116015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5421362529376089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.718111849518344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22287591546398489, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3230922721544673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3725368581486542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.02629011795654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0596306297815357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8286442982433355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6094447750284016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.471130293336499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8753926368556078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7704340762058637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06029802725866723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3182694730426276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7580147435077478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27808518353341405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.695694528831339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4770971971226994, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7038971425074605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7704340762058637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2412030874679135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3182694730426276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7580147435077478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27808518353341405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.759007670263984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.34704827995819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05757686871597127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2695639091487199, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2719604867401735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8622444561100714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1592186950618475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9134963578994946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9009413760106053, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.519118481741719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2799116456910067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8185307397012811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284581101381844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41292654717374133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6352570312186412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19251700727664023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21518370218447536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6547008786142107, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.292981315481251, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03227599374782367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8185307397012811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5140655515093235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0045501236369496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5110294169266503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19251700727664023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.468957224597302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1755823687354126, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7195742255019872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5019060956250752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09036925881173297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8347997539106857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36907421859395817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5421362529376089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6867817812444352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8630490168167648, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15571387917060964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2846911659964954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17972543066323576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4372169587762893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6081236274807206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.362429757050905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.201194297030875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5309669195303875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05757686871597127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1001315977090202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6606959488987747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2719604867401735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14975843313003934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31720158358876066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9134963578994946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.024440762320005027, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0122518365596593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2799116456910067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8787532697208915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2786990852515669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7753614410590335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2203177702713106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7809674516531109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8199989225455049, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0122518365596593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2799116456910067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0943205985519373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.103484382211617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0268650499455347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43044296025767914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6867817812444352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8140572060712665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4770971971226994, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.401113946246669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.819050464245241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2143057206986878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1452612314377129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24211358152757312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1713845254142674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8753926368556078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.056921936026432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18222034685312793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0943205985519373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.382071510895609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.030337556125674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3494207292280072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19251700727664023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9605787333390756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4902271250140984, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6490687797160689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.501768976791998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28757001263207316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4451197103269886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5522364119461535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6528652821370806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7484797812614077, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0122518365596593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.338683375111418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0943205985519373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5812908783267254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2203177702713106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6867817812444352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0839183648888318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15571387917060964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2846911659964954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17972543066323576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4372169587762893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6081236274807206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0940678823649364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.201194297030875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5703065296631954, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0122518365596593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7195742255019872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7894606701906473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284581101381844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8286442982433355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2955695119588513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2733781565996314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.471130293336499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4179712920521217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.853277882846902, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.401113946246669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1221270235548822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3148278910542416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3182694730426276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.821560341288699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7580147435077478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27808518353341405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5277907490004528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6592554304898768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.377547450344161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1221270235548822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3627353100190853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6791665766142936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3761426530504006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14975843313003934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.758973485019298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29070066481783463, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.056921936026432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20115028558982284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284581101381844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4725932569623725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2955695119588513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.056921936026432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2799116456910067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.244925936630964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284581101381844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8286442982433355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2955695119588513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16722140620529383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.471130293336499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0122518365596593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.342863340910591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28757001263207316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4611061736676955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5770956940393983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43044296025767914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.362429757050905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.97161419836766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7484797812614077, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8848188232338985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36883327381558706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5231244920295834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07352746720622938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7753614410590335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4186464638239662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5880853348401351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3230922721544673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02049751556214585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2796276719008974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44979696033566124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3182394749172279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2203177702713106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8144092738700647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.627456490808937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3617433821384902, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6678366486943514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1221270235548822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1833388469357342, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2779093661484311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.653567434486353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5390895125754537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0675101414438398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3274991914820204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5933327014102148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7820829545785372, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.260199149552201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4013532072357195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1616095063374674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3761426530504006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.192226342900716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3421203828345026, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15571387917060964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2846911659964954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17972543066323576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4372169587762893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6081236274807206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0940678823649364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38958739570781775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4100195033930465, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2758583699117594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9278621526941239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48857558692796116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4451197103269886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6049003980070164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1324253497906106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7309358373430364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4522805224376367, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.38374485689611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2799116456910067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04277596897000917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5812908783267254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.107999629823669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43044296025767914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.362429757050905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6508750944423447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4613892566058637, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2512848151640976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1221270235548822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6791665766142936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3761426530504006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7800518164883088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.075187532202931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7195742255019872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13417816001439198, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7299509276568467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.429483153933142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24211358152757312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6867817812444352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.878144078709468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.788665606695416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05757686871597127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9430069607182322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24731700696367967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2719604867401735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.235715049414205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13314420118616155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5914393730547745, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3230922721544673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3725368581486542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.02629011795654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2786990852515669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7753614410590335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2955695119588513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8059005728624699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.943719921567773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8753926368556078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22959104634230565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05757686871597127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02958544709429803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2719604867401735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14975843313003934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6079465202314134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9134963578994946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2944822467448507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18222034685312793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6606959488987747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3494207292280072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0122518365596593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7195742255019872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7299509276568467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.037271240945186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7800518164883088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6829733294156815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7905724173709352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8849035406465668, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23213163334906653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14805074953142566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6791665766142936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03529405831321397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1716473937520621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.310464236166929, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.552796073120905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24442352470953688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5019060956250752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2786990852515669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5421362529376089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5559932134883492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.401113946246669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1221270235548822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17592136300215727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6927509314319742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.915512565678028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0069798659921225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9455175289075295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.878144078709468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6744644713388062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5231244920295834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2786990852515669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6529471299470512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0627275057306385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22287591546398489, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.014029262208979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15571387917060964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1639879170014596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7831160665643175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0268650499455347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12368400715504743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9957484016285356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2017080231261237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4901668401255961, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22959104634230565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49170935093408974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5231244920295834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2786990852515669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.253704752314938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14975843313003934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4902271250140984, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.330120580154368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2796276719008974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41535470917085987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0268650499455347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14975843313003934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2203177702713106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0543292327190246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4770971971226994, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22959104634230565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7704340762058637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2857218248368676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6606959488987747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6025032712906887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.759007670263984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.236646465867842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2799116456910067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5019060956250752, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284581101381844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8286442982433355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2955695119588513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5159652513208637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.376997175593307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.056921936026432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2799116456910067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3126061731926384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6791665766142936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8286442982433355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2955695119588513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5745133000266107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1702632718326313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1169284769024577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4013532072357195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.259564354781974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3829145107159515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22467666627977917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3134446422701438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13325133091316288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24401048009503806, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6667116721812105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7704340762058637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06029802725866723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3182694730426276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7346150341638921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3148203891937921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.231121515291267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4718313382351069, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.360822171625352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.048892744686480194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06029802725866723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2779093661484311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5191386701693546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27808518353341405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3274991914820204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6688288791640584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2538762122800813, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.788665606695416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05757686871597127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08640514575799424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0497042438996016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2719604867401735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5390895125754537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2326342854861576, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8885066752147324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6000195687757695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0302995879021533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6606959488987747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.627196351615263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7800518164883088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5755006004388235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2326342854861576, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3230922721544673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3725368581486542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9162942727131059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19052626074596146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7753614410590335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.507573636658217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45925345091924896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3274991914820204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9772932608558063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2067624007433486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2799116456910067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5799837640674792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8286442982433355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2737699539057314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6404606771664453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.729839270150758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.260199149552201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4013532072357195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093678415909271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8174566667483768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3761426530504006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7800518164883088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9855476426142431, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3230922721544673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.998375606437475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2796276719008974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40428542718581184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.557663372980041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5372382016200048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17263321887843466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.876569533336636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8753926368556078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2634112892892828, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4013532072357195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5231244920295834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8748892675834099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0190208847578065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.461396634970751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5583438739086626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.876109650788974, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.389334418662549, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03227599374782367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2796276719008974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5140655515093235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3182394749172279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0810251834020908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6114152825868593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6822137409873208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6547008786142107, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1221270235548822, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.02629011795654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7284581101381844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8734300090058844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4572573353065965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038625042909368634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.471130293336499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.050014688112562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8699434576036997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17285083231778497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3829145107159515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.701262740346381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14814753920014212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24338878657700463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18689140801880555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7247216668314924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3230922721544673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2971714667231742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0943205985519373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2722828774755115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20572750762644593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32268870771571145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8651593338417101, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6702999866096264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06877324362339464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8185307397012811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5140655515093235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0268650499455347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5110294169266503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2203177702713106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6867817812444352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.193340977622869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1755823687354126, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.440972019220036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6138381036403856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1772950222027205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7034409108499187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.501175433089849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6791707689388656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6970547225547978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.891570199269361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4892513639150287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6827081813331297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13226123766711556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.056617745282058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.896653169278556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2421192994230257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1833627341785022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.835582909926844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.493802403980974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9815771196738504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20941367095233282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8272952372268991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0491405671267906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9372177170394136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.752013812615559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.611890312190762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1344756209511515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07685608960796722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0558885869574999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.018201388775625285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3332935521121004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0485816880794125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4420456849098735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4380150841751449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7872630110105514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1345399214421633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0605433991463293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1963309892847853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6931314072542618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9847278734505334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8500488935668664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5010237572036236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4758865964331687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4001520034859007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2353007840484822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.261930006875269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3899228248527304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3802893066662179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3175776332264938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7216354934806489, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2057199865476611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5367836356831583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6141657629106105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.521107941026412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.008127962264009303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06380709705769638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5387128891960562, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7276300424648656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0761586005924935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5167734386020304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.668681545041374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07672803814252732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11739884600651984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6963434884139832, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.895470938772405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.835526842572523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6177687645711873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5398880857171784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4761690508250638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02062514374269564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36630255206071033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.631155904888798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14316814632194524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6843457750361457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8279668356160259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11262092405088908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5608761988598743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4776757100946818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5746774125827674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.191753041467393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.446194317755563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8835586269245725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.3481662971458155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6666736749632781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6878624875102006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.967976168819224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0953324010351877, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9654080511995558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6997969278172376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2252267567960522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0104524210803834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7539495512154297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9830978931148957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.011454885168393991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6199993368172859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.975173362527057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.845914930270114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.036009164714289, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.290984215851499, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2461943419730701, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4246670544946495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9994886221580002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9389821453060736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5550131446394624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.06616013210114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.759635961741854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9741588642072605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5451811519366745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1905104399975004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20577530390882748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5219005840130222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8220112726585365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3790614962400837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8749990479278416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1320244258645973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7341966591140116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.348264397154779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0123437610606545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6007695355446985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20320247193643476, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9825728431272376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.693429377006852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8005233663045397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9343982600378351, enabled: true}
species:
  - id: 0
    best_fitness: 1.6898265817498626
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10066, 10067, 10068, 10069, 10070, 10072, 10073, 10074, 10075, 10077, 10078, 10079, 10080, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9912
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5935612157640024, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.1221270235548822, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5461466754923019, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5131418965871135, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.7426409739937263, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.17610005097888037, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5417371467881955, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7182890389180887, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9816863972415324, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2490765914174946, enabled: true}
  - id: 32
    best_fitness: 0.5288209558797861
    last_improved: 99
    created: 99
    members: [10065, 10071, 10076, 10081, 10089]
    representative:
      id: 9960
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.129964340318399, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.32609707495809537, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5182339072617226, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4490922486852393, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8769666750476908, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.130914317027326, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.12692618037798964, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4430536032570771, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.6883157251333385, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6884129062906412, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 2
  genome:
    id: 212
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13857625972567766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4120045910606649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6275337470761704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9147668322729541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6756200069034417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17989827336053787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48712053969829605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4784793712511717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419415750853592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32593445952975997, enabled: true}
history:
  - [0, 0.6511756235150951, 0.03277012371935371, 0.1305022437411144, 0, 78, 1, 6, 10, 0]
  - [1, 0.6511756235150951, 0.0606734434910863, 0.1662748031375067, 0, 100, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.1254380332811839, 0.2551995993757614, 0, 212, 1, 6, 10, 0]
  - [3, 1.6898265817498626, 0.29491871534476, 0.3424058358750256, 0, 300, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.261276511638054, 0.36569029085520544, 0, 400, 1, 6, 10, 0]
  - [5, 1.6898265817498626, 0.3801527622100494, 0.4559542261279117, 0, 500, 1, 6, 10, 0]
  - [6, 1.6898265817498626, 0.4371199895437446, 0.4950360295163463, 0, 600, 1, 6, 10, 0]
  - [7, 1.6898265817498626, 0.4310933096692693, 0.4206719046111698, 0, 700, 1, 6, 10, 0]
  - [8, 1.6898265817498626, 0.5051597645102825, 0.4562500060910256, 0, 800, 1, 6, 10, 0]
  - [9, 1.6898265817498626, 0.47988555367035574, 0.49980285973269406, 0, 900, 1, 6, 10, 0]
  - [10, 1.6898265817498626, 0.5558649556844552, 0.49513386838691253, 0, 1000, 1, 6, 10, 0]
  - [11, 1.6898265817498626, 0.628055424955384, 0.5488450765959316, 0, 1100, 1, 6, 10, 0]
  - [12, 1.6898265817498626, 0.6057274200562355, 0.5219319217263725, 0, 1200, 1, 6, 10, 0]
  - [13, 1.6898265817498626, 0.6180668272808681, 0.551230759830093, 0, 1300, 1, 6, 10, 0]
  - [14, 1.6898265817498626, 0.598334723583504, 0.5594220665720281, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 1.6898265817498626, 0.5624532559079652, 0.517879589489947, 0, 1500, 1, 6, 9.98, 0.01]
  - [16, 1.6898265817498626, 0.5575490445879656, 0.481977693366412, 0, 1600, 2, 6, 10, 0]
  - [17, 1.6898265817498626, 0.8100029068605142, 0.5908720940982806, 0, 1700, 1, 6, 10.01, 0.01]
  - [18, 1.6898265817498626, 0.6590107806988459, 0.5769955207392367, 0, 1800, 1, 6, 10, 0]
  - [19, 1.6898265817498626, 0.5991649453595925, 0.5601621514644141, 0, 1900, 1, 6, 10, 0]
  - [20, 1.6898265817498626, 0.6518970460620571, 0.584400010561604, 0, 2000, 1, 6, 10, 0]
  - [21, 1.6898265817498626, 0.557604881618795, 0.5638617417722291, 0, 2100, 1, 6, 10, 0]
  - [22, 1.6898265817498626, 0.669746877770928, 0.5816642679598614, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 1.6898265817498626, 0.6074037876698781, 0.5415573315947355, 0, 2300, 1, 6, 10, 0]
  - [24, 1.6898265817498626, 0.6553925281533249, 0.5709400862237194, 0, 2400, 1, 6, 10, 0]
  - [25, 1.6898265817498626, 0.5638929364340783, 0.43608043534277746, 0, 2500, 1, 6, 10, 0]
  - [26, 1.6898265817498626, 0.598753537972144, 0.5069170528069998, 0, 2600, 1, 6, 10, 0]
  - [27, 1.6898265817498626, 0.7034491064627797, 0.5644047750743673, 0, 2700, 1, 6, 10, 0]
  - [28, 1.6898265817498626, 0.6742770306600895, 0.5433756684948179, 0, 2800, 1, 6, 10, 0]
  - [29, 1.6898265817498626, 0.7038018539078817, 0.5163814189735746, 0, 2900, 1, 6, 10, 0]
  - [30, 1.6898265817498626, 0.6912675409768997, 0.5949651859053862, 0, 3000, 1, 6, 10, 0]
  - [31, 1.6898265817498626, 0.7248863397640015, 0.5982800080350308, 0, 3100, 1, 6, 10, 0]
  - [32, 1.6898265817498626, 0.5768788955845212, 0.5091179041258549, 0, 3200, 1, 6, 10, 0]
  - [33, 1.6898265817498626, 0.6259982954011437, 0.5619680009923488, 0, 3300, 1, 6, 10, 0]
  - [34, 1.6898265817498626, 0.6751173969309329, 0.5790833280258468, 0, 3400, 2, 6, 10, 0]
  - [35, 1.6898265817498626, 0.5943890483508515, 0.49821727911361174, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 1.6898265817498626, 0.5817084257280561, 0.5572842171963075, 0, 3600, 2, 6, 10, 0]
  - [37, 1.6898265817498626, 0.6767297072131564, 0.6702111940914156, 0, 3700, 3, 6, 10, 0]
  - [38, 1.6898265817498626, 0.5937814954487601, 0.4826070560539825, 0, 3800, 1, 6, 10, 0]
  - [39, 1.6898265817498626, 0.7230702887033125, 0.6278497715203235, 0, 3900, 2, 6, 10, 0]
  - [40, 1.6898265817498626, 0.5886473107046877, 0.5578721673622974, 0, 4000, 3, 6, 10, 0]
  - [41, 1.6898265817498626, 0.6319529199269427, 0.4909195175895693, 0, 4100, 2, 6, 10, 0]
  - [42, 1.6898265817498626, 0.6242111998762107, 0.5496813403628723, 0, 4200, 2, 6, 10.01, 0.01]
  - [43, 1.6898265817498626, 0.5498901473703448, 0.4552448676398747, 0, 4300, 2, 6, 10.02, 0.04]
  - [44, 1.6898265817498626, 0.6848615503526587, 0.6278430309269064, 0, 4400, 2, 6, 9.96, 0]
  - [45, 1.6898265817498626, 0.7753162612489598, 0.6012387851432965, 0, 4500, 3, 6, 10, 0]
  - [46, 1.6898265817498626, 0.6026219863705243, 0.4918512889809692, 0, 4600, 3, 6, 10.01, 0.01]
  - [47, 1.6898265817498626, 0.6816599401077196, 0.5223681555882329, 0, 4700, 4, 6, 10, 0]
  - [48, 1.6898265817498626, 0.7004293744532846, 0.5734053829313336, 0, 4800, 3, 6, 10, 0]
  - [49, 1.6898265817498626, 0.8234896468629178, 0.6414304847233008, 0, 4900, 3, 6, 10, 0]
  - [50, 1.6898265817498626, 0.8008966129997995, 0.6627365288100412, 0, 5000, 3, 6, 10, 0]
  - [51, 1.6898265817498626, 0.5719080738572215, 0.5679088780926733, 0, 5100, 2, 6, 10, 0]
  - [52, 1.6898265817498626, 0.8627815396615786, 0.647072905528768, 0, 5200, 3, 6, 10, 0]
  - [53, 1.6898265817498626, 0.5146638606308792, 0.5739153548742602, 0, 5300, 2, 6, 10, 0]
  - [54, 1.6898265817498626, 0.7381597396302308, 0.6060865210835684, 0, 5400, 2, 6, 10, 0]
  - [55, 1.6898265817498626, 0.8621848439817993, 0.6525526290510426, 0, 5500, 3, 6, 10, 0]
  - [56, 1.6898265817498626, 0.7551022918642707, 0.6534601558549621, 0, 5600, 3, 6, 10, 0]
  - [57, 1.6898265817498626, 0.7321315050966172, 0.6171283238824923, 0, 5700, 5, 6, 10, 0]
  - [58, 1.6898265817498626, 0.756265491531709, 0.6049316251418402, 0, 5800, 2, 6, 10, 0]
  - [59, 1.6898265817498626, 0.7443483941072588, 0.5978932387412009, 0, 5900, 5, 6, 10, 0]
  - [60, 1.6898265817498626, 0.7039144731214185, 0.5386743346752818, 0, 6000, 4, 6, 10, 0]
  - [61, 1.6898265817498626, 0.7359084599830463, 0.5322086744637442, 0, 6100, 6, 6, 10, 0]
  - [62, 1.6898265817498626, 0.7261675901553514, 0.6342524295842451, 0, 6200, 6, 6, 10, 0]
  - [63, 1.6898265817498626, 0.8846288282886039, 0.608006655759729, 0, 6300, 6, 6, 10, 0]
  - [64, 1.6898265817498626, 0.7860528793768655, 0.5922552824971332, 0, 6400, 5, 6, 10, 0]
  - [65, 1.6898265817498626, 0.6929457532205067, 0.6138736185641067, 0, 6500, 5, 6, 10, 0]
  - [66, 1.6898265817498626, 0.6834129426291484, 0.6203569721328485, 0, 6600, 5, 6, 10, 0]
  - [67, 1.6898265817498626, 0.7900681000289066, 0.6462835741644157, 0, 6700, 4, 6, 10, 0]
  - [68, 1.6898265817498626, 0.8145486215509213, 0.6294491347755622, 0, 6800, 3, 6, 10, 0]
  - [69, 1.6898265817498626, 0.715728762867531, 0.6216747279173409, 0, 6900, 3, 6, 10, 0]
  - [70, 1.6898265817498626, 0.7140150382574905, 0.6208323145731693, 0, 7000, 3, 6, 10, 0]
  - [71, 1.6898265817498626, 0.8548560078149324, 0.6708734966811014, 0, 7100, 3, 6, 10, 0]
  - [72, 1.6898265817498626, 0.8550068827951027, 0.69297146476543, 0, 7200, 3, 6, 10, 0]
  - [73, 1.6898265817498626, 0.7385974339219268, 0.6677548438178216, 0, 7300, 4, 6, 10, 0]
  - [74, 1.6898265817498626, 0.7999432844908593, 0.6307760025847277, 0, 7400, 4, 6, 10, 0]
  - [75, 1.6898265817498626, 0.7098530153510861, 0.5534846779732985, 0, 7500, 3, 6, 10, 0]
  - [76, 1.6898265817498626, 0.7850182401525342, 0.6300429243375308, 0, 7600, 2, 6, 10, 0]
  - [77, 1.6898265817498626, 0.8293545845828686, 0.6782101799403568, 0, 7700, 2, 6, 10, 0]
  - [78, 1.6898265817498626, 0.7506844186888041, 0.6675638511522226, 0, 7800, 2, 6, 10, 0]
  - [79, 1.6898265817498626, 0.7382320573792365, 0.740415171537826, 0, 7900, 2, 6, 10, 0]
  - [80, 1.6898265817498626, 0.8764446494200472, 0.7181417587325646, 0, 8000, 2, 6, 10, 0]
  - [81, 1.6898265817498626, 0.6425059594825427, 0.6628854620015148, 0, 8100, 2, 6, 10, 0]
  - [82, 1.6898265817498626, 0.7256817394607623, 0.6751226194030098, 0, 8200, 2, 6, 10, 0]
  - [83, 1.6898265817498626, 0.8325365282073395, 0.6812300874423519, 0, 8300, 2, 6, 10, 0]
  - [84, 1.6898265817498626, 0.9202258675420185, 0.679412733450817, 0, 8400, 3, 6, 10, 0]
  - [85, 1.6898265817498626, 0.8554817323630951, 0.6223988165036701, 0, 8500, 3, 6, 10, 0]
  - [86, 1.6898265817498626, 0.7906194227970442, 0.6380046331851047, 0, 8600, 4, 6, 10, 0]
  - [87, 1.6898265817498626, 0.7949921497286399, 0.6503579827167929, 0, 8700, 2, 6, 10, 0]
  - [88, 1.6898265817498626, 0.7278414784644915, 0.7046417690389356, 0, 8800, 2, 6, 10, 0]
  - [89, 1.6898265817498626, 0.8425412390931541, 0.7225854268492377, 0, 8900, 2, 6, 10, 0]
  - [90, 1.6898265817498626, 0.8845744210421687, 0.6978191982952174, 0, 9000, 3, 6, 10, 0]
  - [91, 1.6898265817498626, 0.9251388140668557, 0.6374276593150674, 0, 9100, 4, 6, 10.01, 0.01]
  - [92, 1.6898265817498626, 0.9606667459888891, 0.6591993297875577, 0, 9200, 2, 6, 10, 0]
  - [93, 1.6898265817498626, 0.7808410404756094, 0.6273806355476942, 0, 9300, 2, 6, 10, 0]
  - [94, 1.6898265817498626, 0.8089394092482339, 0.631554226092597, 0, 9400, 1, 6, 10, 0]
  - [95, 1.6898265817498626, 0.9695419226438454, 0.6250568146109432, 0, 9500, 1, 6, 10, 0]
  - [96, 1.6898265817498626, 0.8440888614510742, 0.6306183578209901, 0, 9600, 2, 6, 10, 0]
  - [97, 1.6898265817498626, 0.8577580058421941, 0.6277005437112269, 0, 9700, 1, 6, 10, 0]
  - [98, 1.6898265817498626, 0.7446744865720695, 0.6837193569518609, 0, 9800, 1, 6, 10, 0]
  - [99, 1.6898265817498626, 0.882203176632897, 0.6591949343899465, 0, 9900, 2, 6, 10, 0]
# checksum 36780512b39c5eb5
