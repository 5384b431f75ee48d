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

rng: 14173983361053746476 5026900602733042772 2967678550722801068 345086994362714318 7589622007005460698 12595141085816286935 6557499888364167666 17173952181867814266 4464603522719216467 14473291949591466039 14641959606739717410 16634858726365778698 523630181618082034 3833493599244101288 14998328496795997141 5268764080366898405 6853943303733971607 3335474056818348101 10396611526507006219 117261261281017629 2327874783855715564 18190602070660352212 12344784836451291172 11733664204509097287 14891543413531535688 4413335547413842288 10275893671126888923 14365375789098648978 3191623934662907207 9046947688197270375 14620831948054713059 8422036942057393649 3525343864868507084 3094172430585594507 10314703401103218356 12922735624675133130 3317426375608364380 10893912009314986571 2583748564169439217 13346965697553282123 4473416641888982921 10497406079157337783 501548694820432070 7361481853276593581 7483625471453177883 17285209856698860396 10337420395042783737 13835260210773500832 14622554707559626155 2650449412823735084 7227467501043223636 4329035864632007484 6926001158300938037 11828734769860814158 4531747776571366830 13860221726556022109 4762053593758760752 7897780152435735580 18096706136157730395 17530383977504955055 8307991743821170452 9819222065831063699 4811238348531162613 22859545930205982 7924081280560308208 4193387386566084393 10940629940140869678 10301934505539384711 10527879508014578316 2198867522373742838 4145244606330092759 468021420896817487 8616332440262734776 3141143032200278971 14370761972621108808 8753501435003966777 13599169425093073233 1104142171719726692 2425816000292572449 5433259901371148416 5755332027906270488 12359441309837804363 6352154733733166531 16027631426732674620 3483738302576004029 8157027654343214709 14660580078493572602 6575245811423631856 9008743025451150888 1482454212706326780 7402039520853859784 10620773523566660904 9849338144667027 9444089545863697868 537895584094024312 16850103069263663518 9332273024893938936 9212692608913423307 4792706436824941965 8921421384303856711 2747141203066365600 688389287299296377 10054235226533033984 4628364288912651299 15885537285916145323 15592464759470517940 13445199754797033505 1385383781496691867 152718758050037768 8422712226856998919 836353128473316753 1797030200979039179 307104269921989305 17188977985070531061 8362393446891228354 8464077300172493000 16564420094764965593 5356421502920975926 8845866483503981820 16349854313914777635 16461438982000938384 7023179557289677971 12090113333176455060 12339459305558079138 16553412507262327241 4374400180460648795 17767088324109817192 7299126910955270135 8481006896724024210 14741809541774224783 10901162208105144147 5988757241217207315 9273275396098340970 1721151358184580430 16118308432854712950 16415392656808668936 5849571537197848245 2756181936639553553 8128081114830525327 10893885965599414124 12623073611531930496 6187330934231657057 4497258999044649325 10597566862580412682 9256723959671907634 1923036649819007522 2304912150828941800 14204383188478455613 17175154974753388332 9793581622627965235 4691972646859877616 5733226161629671205 15532610902404995674 6842076201969383415 14933714197609328273 9493462080320539416 8730965895528035554 3849875372653157720 10899952268542363011 7192808012844597745 2642611900639613578 15065981700545663446 1775580157499447195 1969854139463783125 15262454331279268834 17486882714739566220 16089869680322570953 15446236852991473449 16437003418980424019 10393108465948396986 17572481969265385371 1004427987643935180 12159544034176007598 9538496800634145386 7244084625055855687 2202456097515404313 9592926528786428216 3128485493668350571 7171059295640658756 16576716528188847748 7519089532203557321 13152059074839852923 8607565847503091673 13336746616669078918 9184884501436713604 1171654839493975134 7039616671085850886 322257347679791634 18406862757462618135 10335737598227457244 12746659079282505401 1433429783454678240 9717536195221178944 15058621657436227857 12887530674941222467 924884042256120932 12823031294536697141 15103435130044323610 17202254806432001866 1932322027810586971 917897294304672934 12524839137462356607 8620579727982896664 15586588755618212180 8250759652215621950 1788930340527483543 513259099045315339 5446394152124285132 9511307591407035703 13239787046292119487 8503951896012434422 7909880008521874107 12042886400987594162 12907358347148883660 5676948616003875769 5514424523058309282 13917513242624492419 4184784121132771584 15851253068517358767 16762930883431042005 8023607429170799434 8552545479121617875 8451034910967324976 8588484809096467122 13444645363101658616 9429560380885181766 4045562078404216813 15141099314898502377 12586162675774015515 15230877243572386717 9743081057956023463 18432061780755194224 7156204848528686971 9663732134517940053 10455259963593844640 16684087337729092707 7185973656792595477 5740487569134268099 10312301663108289670 12245741745483955785 13758169057384370304 12657438816746376803 6506759505231725842 1600792932492439984 10180834125647258008 4056213147213880550 15077561053339255533 4132064656441309451 5525328557729688758 13508349597146067623 11825817103820901766 10602712298270435033 15963660189342853557 17590066691184705810 12027012884650535175 10732102194798193312 7472540974758864925 14587686705955025794 12480440325814812325 2901254640591781523 13850753319502642881 9050490824056911966 3813376619015322057 9353021470404677112 852868906554896708 4979009424149316484 7009539160523703030 1977784483806637726 10918887024097183233 5228473410256015037 17729319048203946215 4366406113366173726 5260335047858976433 4515497624341125813 11910175051962011766 16893170183282040121 752140930471257417 6506158230816481249 2476860834992012724 16890515831178979525 8992060758460427122 8356928589919820258 11958561414558647609 6433025888985424818 14787496317294581996 9694518588873504957 8466712656649558139 7766945117597768539 12504887201555482818 9537677691341541472 4738083990968832454 2041917678685380317 3912053014584041054 14556125482226468416 683774668133107684 1975154733026100791 9805882160694819040 14956881086428092340 2796616707746391317 11707969201446285188 7371225363652763164 5380606067655766486 16811885524716075506 3831691936649390213 10905817414142273634 6560986609997027604 12575224535575376402 13222068932301293957 2226606347188654000 18336090451366444461 15310184893020751061 11219650443717540238 13
next_genome_id: 10100
next_species_id: 26
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 12, 20], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[1, 5, 8], [2, 5, 12], [2, 6, 9], [3, 5, 7], [3, 6, 10], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8638502921895073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44782239491430004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7633243964723281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8529890503428457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29217484022158174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2195572799686825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.493142498955204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.17165280701685, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3290288016056524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2067409425637758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32881427147757103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16190413422205985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08477533604321766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2263708814651268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7386386471334793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5127641356275917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1081428387710388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.790425452005234, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.656049033488864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.528225000072406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6431391052961797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5960630278302136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08477533604321766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.455262946212673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.030493736766989327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33833540053791356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.360512203320943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5381816905718604, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5477662983545906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9349252945479132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9061487392549663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1900457371791893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6237516815706208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4967290496648989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6671364842482004, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884134635478276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5171964142283554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12462897363840562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24662333933722608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.317848418333431, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3290288016056524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37861510768352136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28458159874857636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5987304762233194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15433395156609053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7703407981927765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7386386471334793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3054808411719844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1081428387710388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.009492989836887, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.05299109931061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8104042620325734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8526705805707488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7103481924611217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3137793456298272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33833540053791356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3450620198319352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7198300451345108, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3290288016056524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2067409425637758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.843821465204778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3930179517324132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7386386471334793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1081428387710388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.334016731862269, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.688957056595841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7001484823970076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06091021343775671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16190413422205985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4494548559770672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05075277679282664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2722117810008944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.100636865009666, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0919231919063226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1071841730824909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7059687297593117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46635585972888755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9622864465035926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2195572799686825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6101257206044493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1372806863742, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8332617606227246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.528225000072406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32881427147757103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8489810223399762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08477533604321766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2199485954845855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05075277679282664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070935722316179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.360512203320943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5381816905718604, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6019356185334415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6646622170255205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1356040113292698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7059687297593117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8419114614532663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6051825532009698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7376871033940701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2981594063560538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8101400257041435, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6353169964990972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05547337041615727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36907421859395817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.129731181687873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.390434838187234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6214267366001531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8012271504915912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.283832523224799, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.688957056595841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6646622170255205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7059687297593117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8419114614532663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3502050723131767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42724796046360947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5588109149360783, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5104333328186619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.010751597095935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7386386471334793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6237516815706208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6209424003473636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1097140777648682, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9115472152811959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1356040113292698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1282787837881193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44782551364671574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5499129205338347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6836090828845302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8747756960741826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1891577730671923, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.878573523003974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884134635478276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8638502921895073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14777167599754304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.688957056595841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5615893770512421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3916029760581046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8220691838818153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7064930288341813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4532960133249919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070935722316179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7981575063281137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.942421792850962, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.583280796830678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884134635478276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36332518160832683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1246388253908663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6237516815706208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5270554475491455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.542254191746892, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9748029045380383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7963471695628099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44782551364671574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6716514927344173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21453936465323653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5547567782552151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.009492989836887, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8201288529343005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884134635478276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07292414769321047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12462897363840562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4328315790128547, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42708369110967404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2067409425637758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5987304762233194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7796483411198831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2263708814651268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7386386471334793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.27955670539475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6689533672925028, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6422329067769015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37861510768352136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4585945083505338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32885730301447413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2950395669849293, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6914008803105738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06806678539811828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5541872566765813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1314839076663064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31627572636672313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070935722316179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.569828206077915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7634802935883735, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5254151078626585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1415767816759246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09231674516071092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6237516815706208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.337255924667932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.866074997129654, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7023949811692551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03338712225479336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.852734212791682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0963665891332176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15801806976583804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4014002749870453, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39796800169509633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7059687297593117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1790708849633451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.493142498955204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8012271504915912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03053169341543427, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2344878757118907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.635689097403032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18901038398046222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5603235308795118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.129731181687873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9622864465035926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7599125141582239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8012271504915912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8988115780340737, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5313968597940724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37861510768352136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.013673044409498448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9455968945594843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24265389560137823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6716514927344173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4186464638239662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3925668549447051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32885730301447413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.009492989836887, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8201288529343005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2067409425637758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02049751556214585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0029723907627538793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8511884434554784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9039928589814147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8140192868219869, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.688957056595841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1415767816759246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5960630278302136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3137793456298272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7585983006398265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3450620198319352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0833429948937774, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.105499792499779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7862422195183119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.432158572271622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.273292003648132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.870862578646489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6646622170255205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8526705805707488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3137793456298272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4532960133249919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3450620198319352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5568529259979431, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5310727642423192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14607004020772912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5541872566765813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5799729755062546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7634802935883735, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1415767816759246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5960630278302136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3380392072680487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25529044909009063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33833540053791356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5307043504340677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1097140777648682, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4613892566058637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44782239491430004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09611865084657117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7059687297593117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857076470511332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4781188960272624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2195572799686825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26784932000454437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6689533672925028, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9827734103279187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.000342611646844293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43812633060315354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16812548432134047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42715895416935923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2011649660376158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0619554328686576, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5615893770512421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01083878442977253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5213583174251333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8144359963372609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6384006393052306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7386386471334793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6925670547758622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.522289461492583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6671364842482004, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6019356185334415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1415767816759246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5960630278302136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8419114614532663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6051825532009698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33833540053791356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42724796046360947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6689533672925028, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1071841730824909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05623020985384386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1282787837881193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8703915589397503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8489071268158244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070935722316179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.616808619769376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1891577730671923, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6422329067769015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20229528242723582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4709404882601935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6716514927344173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31500005434876865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21453936465323653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32885730301447413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.736440535702757, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37861510768352136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5213583174251333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44782551364671574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21453936465323653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32885730301447413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8588198689368483, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6609739287371503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.432158572271622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29464223252468913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03529405831321397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7348226060134219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18901038398046222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5603235308795118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3930179517324132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.493142498955204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.187686182946875, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5756667867456007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5615893770512421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6772656066905114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.129731181687873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6192155846555899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8511884434554784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6657931789510761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.17165280701685, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6422329067769015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5615893770512421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6772656066905114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44782551364671574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3989353452279634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8396474559427705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360089814500753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.009492989836887, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6353169964990972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3160800314629511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5603235308795118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6039533759646463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8012271504915912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.358987675891881, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12933537140563017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4345266647251558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.432158572271622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2128363343626232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3147850611865206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47079267534888486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9538112283736568, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.688957056595841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37861510768352136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49170935093408974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8526705805707488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6899072271596527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21453936465323653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3450620198319352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.009492989836887, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.528225000072406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8713419683583976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16190413422205985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08477533604321766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4287186800833844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05075277679282664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.360512203320943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6226474187688433, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33091457188641527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32204163834626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11903428418649808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.616808619769376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9021253571818213, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5104333328186619, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8061018931773956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.043710909965060885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33833540053791356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6209424003473636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1097140777648682, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9497291602585072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6015491648787138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5085745204010634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16190413422205985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08477533604321766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05075277679282664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070935722316179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.360512203320943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5381816905718604, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2867146032310684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.852734212791682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3930179517324132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0890989245119407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1411617513372824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15801806976583804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.020100153791613895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.542254191746892, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6019356185334415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6646622170255205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1356040113292698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49704055510597245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6847963985341534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6051825532009698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7376871033940701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42724796046360947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6689533672925028, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9497291602585072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.528225000072406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30767970684651785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16190413422205985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34805403542367064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.078248661629286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20601684539598453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.360512203320943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5381816905718604, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03338712225479336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.852734212791682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4718313382351069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15801806976583804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4014002749870453, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8201288529343005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7884134635478276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.048892744686480194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5213583174251333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8703915589397503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3550786445847533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070935722316179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.616808619769376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2337898100551445, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1836584615509076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2067409425637758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6443788272539663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.852734212791682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2263708814651268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4014002749870453, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8885066752147324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2503715924030576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1025523153873482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8638502921895073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05075277679282664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1643051337523527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.360512203320943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2067409425637758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.008099743093158085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19052626074596146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1314839076663064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04925951547541091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2874535868339851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7634802935883735, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.085387449786026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44782239491430004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8490095276794429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2707547441738896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2195572799686825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6101257206044493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8078726240294387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19571409633135134, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.656049033488864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1415767816759246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7313121583439091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4376844488021874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25449266138044324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33833540053791356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1097140777648682, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3669645186103603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5796329726546089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5172524139215846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5213583174251333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8703915589397503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5717791223471475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20821243350710694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.616808619769376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8588198689368483, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3384916972522835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7059687297593117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6412487565797366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6716514927344173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26699442295578235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21453936465323653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6689533672925028, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7815125191131084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44782551364671574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4459067884210737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1891577730671923, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6483862065851058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.385766942082849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8399415081131192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5987304762233194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08477533604321766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2263708814651268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426897320233707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8679949464609726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.17165280701685, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4338208002915698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2067409425637758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4554041867130125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4365435697838833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.310009336814233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4014002749870453, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8351455152391296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18901038398046222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8638502921895073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23345291754123715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5123026701784963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8012271504915912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0257171921441057, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8201288529343005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.223563077467523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8630466960816627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30745922664448405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8511884434554784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5270554475491455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.408078536933691, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9497291602585072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5615893770512421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3053204646322541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5213583174251333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8703915589397503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5717791223471475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070935722316179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.616808619769376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5381816905718604, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.688957056595841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.050793967075636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3053204646322541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8526705805707488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22101458286847542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3137793456298272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5717791223471475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23145271063999384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.942421792850962, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.656049033488864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1415767816759246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5960630278302136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8419114614532663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.501175433089849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6619586663257442, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.432158572271622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2195572799686825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6101257206044493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14933017665251552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.003032274170855, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5860546095647234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8979733880653638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12515491593798367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16812548432134047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.007383286499016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8489071268158244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8078726240294387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.942421792850962, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9497291602585072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03338712225479336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.852734212791682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3930179517324132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.740886002763239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6578833285913446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.360512203320943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.914626632404264, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7052011127867717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1071841730824909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6785970623538853, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0996589937179304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26178188925038004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6476698187695049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8489071268158244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.343713233867321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1235866730247798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.801992756767615, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5230167311558187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5541872566765813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1314839076663064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04925951547541091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0013715411884696188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.397213637978962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7634802935883735, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6019356185334415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06508505979703588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8419114614532663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6051825532009698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6237516815706208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9740067935587855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6689533672925028, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.377038428271568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.852734212791682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3930179517324132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15801806976583804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7307452390642861, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6422329067769015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37861510768352136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4027012678117091, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5132421859041754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6716514927344173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21453936465323653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32885730301447413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.009492989836887, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.494678312860366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22768550059336917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.432158572271622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.093177645191216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5010237572036236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1071841730824909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8220486778421762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07933853858878068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08949140464592437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9622864465035926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8489071268158244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.343713233867321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07351658225475738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1891577730671923, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2851814058355622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9538492516979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44782551364671574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6716514927344173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1697895531725172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32885730301447413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.127942785670732, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4852832615423592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5541872566765813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16812548432134047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.012685689552326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.355767827130598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9575726411240237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7634802935883735, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4493144432952443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15738231531795321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11739884600651984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4557560957700577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8489071268158244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6101257206044493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07351658225475738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0523966078612803, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30820567725328163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091576345151961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3988094870663895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5987304762233194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2755648688091641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2263708814651268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7386386471334793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.597543704190746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1081428387710388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.778471796662476, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3290288016056524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03338712225479336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.06799569750336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4616244078160332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5565660393757987, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44782239491430004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7059687297593117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6101257206044493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6802690500111876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4894661760828478, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20832019191482715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3573073800973217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5541872566765813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06341819450088927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1314839076663064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8511884434554784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8835586269245725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7634802935883735, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.793868743573017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9021659770564249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6772656066905114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6460470949948153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2998161612883313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8511884434554784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19949927716625404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.758508884421063, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9497291602585072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5615893770512421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3053204646322541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5213583174251333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9586762374082607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7964800374768422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5717791223471475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3070935722316179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.360512203320943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8588198689368483, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6353169964990972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18901038398046222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011454885168393991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6171943355074025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1035772007935154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.493142498955204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13139390816929497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.17165280701685, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.688957056595841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12317918190840402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5987304762233194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16812548432134047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1246388253908663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8078726240294387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8392911839709076, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44782239491430004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7059687297593117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4512721987494578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7485762783970695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9879701275722506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5270554475491455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.542254191746892, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5756667867456007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5615893770512421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6772656066905114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8186526659317503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2998161612883313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33833540053791356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.542254191746892, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6791842747943654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1232555279028325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6221902478644333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8749990479278416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9115472152811959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1071841730824909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.521813492726395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1282787837881193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44782551364671574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9622864465035926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24163664807980245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.343713233867321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07351658225475738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1891577730671923, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7644013006726336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8526705805707488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31894600509950566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.178654555078937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04925951547541091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9056939097545748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3450620198319352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7634802935883735, enabled: true}
species:
  - id: 0
    best_fitness: 18.619825506507237
    last_improved: 42
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9917
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2499733940049813, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.09906052416891853, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9206266645079665, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.034250365829033916, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.8032342348232027, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5581951191544864, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8511884434554784, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.542254191746892, enabled: true}
champion:
  fitness: 18.619825506507237
  generation: 42
  genome:
    id: 4251
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8638502921895073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
history:
  - [0, 3.1840072001055435, 0.05507722553990772, 0.3433417679601706, 0, 45, 1, 6, 10, 0]
  - [1, 6.647480618999126, 0.26776413256119397, 1.071398588647407, 0, 110, 1, 6, 10, 0]
  - [2, 6.647480618999126, 0.3382129235138438, 1.0792003106768253, 0, 200, 1, 6, 10, 0]
  - [3, 8.30393487825708, 0.912460557749057, 1.6876610208900684, 0, 341, 1, 6, 10, 0]
  - [4, 13.034488101268476, 1.4739800065391808, 2.4076608430367505, 0, 416, 1, 6, 10, 0]
  - [5, 13.034488101268476, 1.7580789652350406, 2.801911331227478, 0, 500, 1, 6, 10, 0]
  - [6, 13.034488101268476, 2.0396380889885295, 2.8653849425098716, 0, 600, 1, 6, 10, 0]
  - [7, 13.552902804334162, 1.7671085051079267, 2.7254470706413354, 0, 755, 2, 6, 10, 0]
  - [8, 13.552902804334162, 2.16473796142222, 2.9237242255907736, 0, 800, 2, 6, 10, 0]
  - [9, 13.552902804334162, 2.3453473854410323, 2.8542094059071514, 0, 900, 1, 6, 10, 0]
  - [10, 13.552902804334162, 2.3686302954671112, 2.933308296205927, 0, 1000, 1, 6, 10, 0]
  - [11, 13.552902804334162, 2.3672769827592957, 2.951590327497036, 0, 1100, 1, 6, 10, 0]
  - [12, 13.552902804334162, 2.478559388777896, 2.9767321758821836, 0, 1200, 1, 6, 10, 0]
  - [13, 13.552902804334162, 2.765824779728539, 3.3708079684935015, 0, 1300, 1, 6, 10, 0]
  - [14, 13.552902804334162, 2.6002855402386786, 3.2463441550876126, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 13.552902804334162, 2.3843799043756353, 3.106333163169052, 0, 1500, 1, 6, 10, 0]
  - [16, 13.552902804334162, 2.621804078030245, 3.3324847623491314, 0, 1600, 2, 6, 10, 0]
  - [17, 13.552902804334162, 2.6020323247172916, 3.335217255371339, 0, 1700, 1, 6, 10, 0]
  - [18, 13.552902804334162, 2.850764281177675, 3.533097879007811, 0, 1800, 1, 6, 10.01, 0.01]
  - [19, 13.552902804334162, 2.5223655420341955, 3.220258349387798, 0, 1900, 1, 6, 10, 0]
  - [20, 18.332466564168698, 2.8276849455322606, 3.783538571070776, 0, 2020, 1, 6, 10, 0]
  - [21, 18.332466564168698, 2.7952567343383077, 4.118664845834449, 0, 2100, 1, 6, 10, 0]
  - [22, 18.332466564168698, 2.6275504914731886, 3.7286669702708597, 0, 2200, 1, 6, 10.02, 0.02]
  - [23, 18.332466564168698, 2.3323456062746697, 3.86070879913585, 0, 2300, 2, 6, 10, 0]
  - [24, 18.332466564168698, 3.138912903719721, 4.105044200760445, 0, 2400, 2, 6, 10, 0]
  - [25, 18.332466564168698, 3.165907481497342, 4.064601222112537, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 18.332466564168698, 3.3290126112985825, 4.28144224699985, 0, 2600, 1, 6, 10, 0]
  - [27, 18.332466564168698, 3.3272180645436333, 4.139571428274903, 0, 2700, 2, 6, 10, 0]
  - [28, 18.332466564168698, 4.128136854817266, 4.984019057813892, 0, 2800, 2, 6, 10, 0]
  - [29, 18.332466564168698, 4.6149436951111, 5.018743064635494, 0, 2900, 3, 6, 10, 0]
  - [30, 18.30466625218593, 3.494090222567097, 5.253442874887993, 0, 3040, 3, 6, 10, 0]
  - [31, 18.30466625218593, 3.8316142324478024, 4.654919132971793, 0, 3123, 3, 6, 10, 0]
  - [32, 18.30466625218593, 4.228005927384039, 4.558613703790063, 0, 3237, 2, 6, 10, 0]
  - [33, 18.30466625218593, 3.7030146800287627, 4.8583058541934045, 0, 3352, 2, 6, 10, 0]
  - [34, 18.30466625218593, 4.082388766251918, 5.094710393433752, 0, 3454, 2, 6, 10, 0]
  - [35, 18.30466625218593, 4.199230768864252, 5.135526495398415, 0, 3550, 3, 6, 10.01, 0.01]
  - [36, 18.30466625218593, 3.3894960966472145, 4.787002544619294, 0, 3600, 2, 6, 10, 0]
  - [37, 18.30466625218593, 3.6050834431716465, 4.649560454256024, 0, 3700, 2, 6, 10, 0]
  - [38, 18.30466625218593, 3.484027984380087, 4.31745980235929, 0, 3800, 2, 6, 10, 0]
  - [39, 18.30466625218593, 2.9445564662204498, 4.070035748544427, 0, 3900, 2, 6, 10, 0]
  - [40, 18.30466625218593, 2.3500737992789156, 3.4374936395582227, 0, 4000, 2, 6, 10, 0]
  - [41, 18.30466625218593, 3.1905628345117476, 3.8030316706841134, 0, 4100, 2, 6, 10, 0]
  - [42, 18.619825506507237, 3.832932353743361, 5.4844555345051464, 0, 4251, 1, 6, 10, 0]
  - [43, 18.619825506507237, 3.945926042781109, 5.252302044137374, 0, 4300, 1, 6, 10, 0]
  - [44, 18.619825506507237, 3.3949004080466922, 4.777776504208751, 0, 4400, 1, 6, 10, 0]
  - [45, 18.619825506507237, 3.6384503683463163, 4.690759941150142, 0, 4500, 1, 6, 10, 0]
  - [46, 18.619825506507237, 1.80945168591988, 3.060173197839322, 0, 4600, 1, 6, 10, 0]
  - [47, 18.619825506507237, 2.853493249143244, 3.7105670214450877, 0, 4700, 1, 6, 10, 0]
  - [48, 18.619825506507237, 2.7924100391144258, 3.9139145862211366, 0, 4800, 1, 6, 10, 0]
  - [49, 18.619825506507237, 2.326881100028684, 3.9431929417855685, 0, 4900, 1, 6, 10, 0]
  - [50, 18.619825506507237, 2.6642820638090257, 3.764102051432303, 0, 5000, 1, 6, 10, 0]
  - [51, 18.619825506507237, 2.4561526101504483, 3.6191635934388215, 0, 5100, 1, 6, 10, 0]
  - [52, 18.619825506507237, 2.780142716311043, 3.742532953223487, 0, 5200, 1, 6, 10, 0]
  - [53, 18.619825506507237, 2.4370158784221947, 3.410054437930816, 0, 5300, 1, 6, 10, 0]
  - [54, 18.619825506507237, 2.3788380092220716, 3.6063904222576224, 0, 5400, 2, 6, 10, 0]
  - [55, 18.619825506507237, 1.8631012309348958, 3.1046121089959557, 0, 5500, 1, 6, 10, 0]
  - [56, 18.619825506507237, 2.5730098512686634, 3.6507178019668776, 0, 5600, 2, 6, 10, 0]
  - [57, 18.619825506507237, 1.5141998616511854, 2.6449361359935457, 0, 5700, 2, 6, 10, 0]
  - [58, 18.619825506507237, 1.8803922793095693, 2.779440389154124, 0, 5800, 1, 6, 10.01, 0.01]
  - [59, 18.619825506507237, 1.8085240903725177, 3.0513688771327674, 0, 5900, 1, 6, 10, 0]
  - [60, 18.619825506507237, 2.1256845358143552, 3.1533276462823183, 0, 6000, 2, 6, 10, 0]
  - [61, 18.619825506507237, 2.777910981814255, 2.9820617426723697, 0, 6100, 2, 6, 10, 0]
  - [62, 18.619825506507237, 2.6605656664372663, 3.0304182685405316, 0, 6200, 3, 6, 10, 0]
  - [63, 18.619825506507237, 2.1319614489461807, 2.6996537477526896, 0, 6300, 1, 6, 10, 0]
  - [64, 18.619825506507237, 2.217128530086203, 2.5528543145658387, 0, 6400, 1, 6, 10, 0]
  - [65, 18.619825506507237, 2.3418180575045424, 2.9979339431343535, 0, 6500, 1, 6, 10.01, 0.01]
  - [66, 18.619825506507237, 2.020888403135174, 2.751317563681939, 0, 6600, 2, 6, 10, 0]
  - [67, 18.619825506507237, 2.3056156744336755, 2.9731580610512163, 0, 6700, 3, 6, 10.01, 0.01]
  - [68, 18.619825506507237, 2.5869638185546058, 3.0763824010490723, 0, 6800, 4, 6, 10, 0]
  - [69, 18.619825506507237, 2.4146882545162778, 3.1461308591196806, 0, 6900, 4, 6, 10, 0]
  - [70, 18.619825506507237, 2.8553167891416793, 3.733910821532242, 0, 7000, 4, 6, 10, 0]
  - [71, 18.619825506507237, 3.3346701830236807, 3.660001108290691, 0, 7100, 4, 6, 10, 0]
  - [72, 18.619825506507237, 2.987974068901563, 3.664565094623144, 0, 7200, 3, 6, 10, 0]
  - [73, 18.619825506507237, 3.0380172080477297, 3.801848841087102, 0, 7300, 3, 6, 10, 0]
  - [74, 18.619825506507237, 3.0494318119676844, 3.627511631978139, 0, 7400, 3, 6, 10, 0]
  - [75, 18.619825506507237, 2.551078423444365, 3.400167328810939, 0, 7500, 2, 6, 10, 0]
  - [76, 18.619825506507237, 2.8871922372513423, 3.8140491860328076, 0, 7600, 4, 6, 10, 0]
  - [77, 18.619825506507237, 2.2851436941059573, 2.869960608043466, 0, 7700, 3, 6, 10, 0]
  - [78, 18.619825506507237, 2.241645944485009, 2.7674136642374387, 0, 7800, 3, 6, 10, 0]
  - [79, 18.619825506507237, 2.1775049369376003, 3.1033620198120726, 0, 7900, 5, 6, 10, 0]
  - [80, 18.619825506507237, 3.086628715757642, 4.001548094663542, 0, 8033, 3, 6, 10, 0]
  - [81, 18.619825506507237, 2.4619835774258245, 3.53741419193068, 0, 8100, 3, 6, 10, 0]
  - [82, 18.619825506507237, 1.8237022684367914, 2.789683055109256, 0, 8200, 2, 6, 10, 0]
  - [83, 18.619825506507237, 1.7957823500696295, 2.4091261736920027, 0, 8300, 3, 6, 10, 0]
  - [84, 18.619825506507237, 2.365645775921367, 3.6398812905929243, 0, 8400, 3, 6, 10, 0]
  - [85, 18.619825506507237, 2.893284724804867, 4.2104313576164785, 0, 8535, 3, 6, 10, 0]
  - [86, 18.619825506507237, 3.102643639381467, 4.266360550398482, 0, 8600, 2, 6, 10, 0]
  - [87, 18.619825506507237, 2.5560527922226304, 3.900202461322848, 0, 8700, 2, 6, 10, 0]
  - [88, 18.619825506507237, 2.5914518871166297, 3.8333047793156907, 0, 8800, 2, 6, 10, 0]
  - [89, 18.619825506507237, 2.8222338797267685, 3.824530497795011, 0, 8900, 2, 6, 10, 0]
  - [90, 18.619825506507237, 3.0544452697912616, 4.349607997249897, 0, 9000, 2, 6, 10, 0]
  - [91, 18.619825506507237, 3.302679739466261, 4.7223744547243305, 0, 9100, 2, 6, 10, 0]
  - [92, 18.619825506507237, 2.804648529402252, 3.9204494995124834, 0, 9200, 2, 6, 10, 0]
  - [93, 18.619825506507237, 2.3979253955339095, 4.002549825244532, 0, 9300, 2, 6, 10, 0]
  - [94, 18.619825506507237, 2.232484497456314, 3.6219947731363997, 0, 9400, 3, 6, 10, 0]
  - [95, 18.619825506507237, 3.1598167477401167, 4.397122308963413, 0, 9500, 2, 6, 10, 0]
  - [96, 18.619825506507237, 3.2807166448620264, 4.343039913174976, 0, 9600, 2, 6, 10, 0]
  - [97, 18.619825506507237, 3.084278529777182, 4.462960979360425, 0, 9700, 1, 6, 10, 0]
  - [98, 18.619825506507237, 3.0707220083335898, 4.548928069224535, 0, 9800, 1, 6, 10, 0]
  - [99, 18.619825506507237, 3.00984075241046, 4.465551706831074, 0, 9900, 1, 6, 10, 0]
# checksum e9692ca73424026f
