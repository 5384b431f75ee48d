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

rng: 4322358160104675090 3444057822733245116 7798995052089554002 9756228056728146900 189933627788313842 14206786147160639929 2987234024684963584 14051123038555437073 2712794879538202592 14184161122428383467 15684529052977852181 14046779961922186482 2643553629564504736 4807661983676209774 16279825740944572484 965623270268678654 11012739492585506610 7520456416340096093 5679878131326869314 2215136311312331191 11341272236059604805 9177359132007589757 5088129277786150872 11464161591797680062 4763278473399061079 13116617420445812991 9276158247524610117 12547039967492432542 12696756771774242060 1378755099073078322 15686709647516642438 10038837045934887731 17333021022778124113 9492639960934094520 6454346210997841878 5194949977827859357 9569216979029880845 15254318785614537293 4442709221393293609 5885463449511185304 5577234563435214382 11675133934834153988 16097658787481931250 7232447546317793274 2870902042954343681 7278441230192775071 15989394893938351179 9936052293541843534 17490043391254914897 9642321180051983644 8404173697845714774 6438471719173912412 13532107212305297194 16583855148998457399 3493197336431620260 11124190637525247662 4358648032092956685 11212806970674104445 2294088657761571498 4326574023967478065 15925021757721762435 12260751039292386673 15614969288628221727 12848387103529472583 2908921136150959725 7849892849064761896 1372381544456937637 14452121197792336357 8960656503816162306 11911846503229870246 17271297286795624051 7052454345454417957 4824532248880945547 11134668005030817389 6316510987191845515 2175636084523506073 16868896855034652556 7349275773044706765 9423103934548416771 1705758301614199681 66344104020304611 15391910436307887539 7595295620754269192 2441650499922555217 5965392627742490593 3368512674482179653 11084474502570627279 15247097121294482081 8333417221433756086 10586852523328588412 5902816791802486627 12795161694646057951 10356263988174716660 5250582410393012405 2546369584777099662 15087849156436982843 11787248211938124929 18133048653749651265 10383555642513053168 14301658304182832061 10602405497772601502 9623949602590833977 6913316902509061573 11410174316981498934 2133527618042577444 16263955679387717880 10547571151450342475 1509665291720515766 17673546591298464048 8697160297121495753 15984020526749985224 15375342563174242320 14334953347735996227 7601530380839536859 8014804481972422675 12659109092209830879 813564477597309117 9689669785062073038 14823592596160382199 3134500293578603416 5882721475279022468 2916438677098422510 16544791770108543589 13368161642845217483 11354436147478062833 13076364441251901527 12311577621166604783 5471051178503924717 6736089233958906522 6865078589802406569 16055006992762846351 9446588689864812271 6205631237787366815 10714901268401032256 10247579203130859925 7529173061639659756 4359328999303930232 760877128777499357 5130200089777770881 1337324218902272236 11457444106964638295 12573118498946449606 10964736612009965665 16241666576259573315 8565750593119005033 3072969775116352215 16158767042369101495 5544542903078264453 8756166501975640291 3561721938968518242 12461933057807772017 5560013486169625447 9795189825570596671 854973947111472284 12930206582220180218 12350640018738380204 11797959163948945732 243336336170845018 13917285303340839816 268973872883026060 14523887487984037467 2261324437162041894 16405842672936993614 12632199340779633695 3896584550254876005 6493400619458601811 18022308973144182751 17894376916585672010 1329728083619712967 3641678339637900500 5709649270230309382 1018144093577379369 16445409022632839423 6420998051809697356 9071489626762906369 11940152368845381186 1169385524730030858 2873106725871267087 3052919076704549512 10932804295148909810 5554454652993908044 6961869817263862214 17526050028493418650 6930202428317955750 2728426203821945512 3834376956972660800 13915333739986080810 18066612518693837721 9375485700030571786 1616724407579571300 11824491448310023554 6709377641842028661 1805046669297166070 8963041009996258642 12098805847973388790 2271818293533564090 1342880600512024327 9918404139658903034 5391977957686696696 10826958716283901260 8875202484941139004 4914605259076289294 8523418967223510912 16397381786986504820 12383888772279482322 3400407195839534676 2790054825775905668 17995059694521265673 11472253174243720431 2588511909860035070 1231241390170123631 2404141398447974342 14572246031624288745 5308135628323675198 10264495905007233500 5492952741727029121 3783822259619839250 1174319487085565449 7743964195753520951 11524879391883119912 4600609380480366284 8035514359014413609 2130077674556888238 12226435374637687849 11776165756200281295 16548986155628779338 12558321946374111276 4374418730046745716 17650556293455844552 5742705775151362290 8838254041386601373 9613438998700327534 17417496012520956278 930401054872572839 6668937986514836335 11304548445051215075 2190539584627005226 5900429876277698525 8821415274598881139 13371802713988246741 10537808929665925319 17700248068296087404 1991864818610946240 7172406751985087826 7944275638735563060 669666723056571775 18161229275330350489 6075655677300030081 17122459439326029324 2950388783058756 13427464903783004312 14999585039804005792 10099202854052735667 5898449612044712252 12563695233532641374 1653557155238480277 12471510151132850653 20395948998997111 12218674112112646814 10654747694222761849 2202158251459523343 3357433598876513065 6869077136885281529 15540508051233703400 18009936761636894812 11576956872752166948 4174776847898846423 5655936565907552856 4344140411502775138 4829683461045138921 18231682410374034479 16742729416130039 3311497632435701214 13985785009693483497 12092701026457711308 4621929065614816181 2665049400399372756 15817988265768659779 525839394865361429 7320436022632456338 3902156158537466051 15395974852357534135 2142873733908224067 7795358061372462777 4598008768454115047 4335964999359484577 7560413218484639176 6054437427462221667 16813025428857999318 6363652401746782165 14421115398384557980 16706939644949704237 14152649351306820999 182305967278697662 4160623496023622514 11989448280699833453 153620312447580898 17454622904773653321 10879634891158582462 8303681990310817950 351328576197144097 6641514141211265732 8268279496645506335 13470922991452146478 6551481981496388924 8059608593452219070 12424403389013235556 6616718152648305374 11203482339468222937 7805517304732570458 13640064187369991676 12069939372042589733 249
next_genome_id: 10000
next_species_id: 140
threshold: 6
innovations:
  next_node: 18
  next_innovation: 38
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [2, 13, 28], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 16, 34], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 17, 36], [9, 7, 21], [10, 6, 23], [11, 7, 25], [12, 6, 27], [13, 7, 29], [14, 5, 31], [15, 8, 33], [16, 6, 35], [17, 6, 37]]
  splits: [[0, 6, 12], [1, 5, 14], [1, 7, 11], [2, 6, 10], [2, 7, 13], [2, 8, 15], [3, 6, 16], [3, 7, 9], [4, 6, 17]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6323880943450104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9749046315694139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35252391754821244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4301900206672031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6323880943450104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9660283780012544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2647197198790474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6183167809490758, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5873900987018161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11614574852127413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5278304335735788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.822591586565636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5936186043379634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.563241827030361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42254309195424333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9218014452863281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12688588383500354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11614574852127413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7397392971765733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7734156761410986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2668099450999343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6680992732580716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6595924219086311, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6323880943450104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5331537754733288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4740280223433113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.571251887860883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4080927602577167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5760032849083431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24436868055074212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3048444992535124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9218014452863281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.614446676992808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9581491961256168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5845618939057315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3588768003096621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09025082116335997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1972681691589634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2766264413253354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44227861419265224, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05196813542588252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.563241827030361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0863716964329497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0557831912444064, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2454285253412447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8084733210580523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.69173145351044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11614574852127413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13190281975258128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4775042622616088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3071772835773685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42254309195424333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1680192244240049, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23639702568566912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.283875411650862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0544758117091695, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7070494393056164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.055749510125925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07095035878221523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.242024951819336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.115924508366286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10355780529371705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6287136091575944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8260729165282064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20168890351383872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9218014452863281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1787112048465285, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.945842386622825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42607021208092904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9936636427144401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.055749510125925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07095035878221523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.242024951819336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6257728459290726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.115924508366286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5672255421386787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3933275639860192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8260729165282064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725568125038348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5338823366398305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6323880943450104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7531956674193996, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21588880911481484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7762258222111984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.869590030968958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.2009223362162915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7282080690087722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.554530222325292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.84738219867997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5848689812362138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20954969340939877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3272513459933495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02091619131472494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8788441776575864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1478265485657586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3728699919268021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22303383591798703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.2009223362162915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0993364120022078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.118490865068065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1721316907904386, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.315605679570163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5848689812362138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20954969340939877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3272513459933495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02091619131472494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6630203013364055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7707432650513307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.869590030968958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9202440080914636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.2009223362162915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0993364120022078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.270675424121543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7486369486699123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.84738219867997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.873951538381395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34142997172272904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1488855147046002, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02091619131472494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8788441776575864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5557423999562803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028930761164113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7123684673523327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.272723062066288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7282080690087722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2315080176027884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.554530222325292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.84738219867997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5848689812362138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20954969340939877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0080318478265706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02091619131472494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8788441776575864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1452439989099349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.869590030968958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.574109555467222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.2009223362162915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.025604812960668966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0993364120022078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0325890533445685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1141210846844336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.513388408804537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.84738219867997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7339728532410146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3796798274577262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3272513459933495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02091619131472494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8788441776575864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.869590030968958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6015030641661563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.6462270540803186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0993364120022078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.554530222325292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.030792403246627697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8834811790176722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.84738219867997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7339728532410146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20954969340939877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3272513459933495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02091619131472494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8788441776575864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.869590030968958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1558633487982504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42446376534689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.2009223362162915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7282080690087722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.554530222325292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6552892151660646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.84738219867997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5848689812362138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20954969340939877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3272513459933495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15201435845870573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8788441776575864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.869590030968958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -6.2009223362162915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.163849316639592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7282080690087722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.554530222325292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9163864216964247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.84738219867997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5848689812362138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.510850965131466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3272513459933495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02091619131472494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8788441776575864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.242476457213857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0037208115260958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5008497997983103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9806369124018426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08080428545492246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15391441068355477, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3749181879267808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.355970658675022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4674568499821168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7436614651172015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9518297386970385, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6200358191511752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18074745506688972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1311023957853248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9700879464012699, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29992326926929835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0827541672335372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18838308428622222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6614231803536167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8305886797646569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1015784282709005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3350269770723455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3981298714037407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4463209384423754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.898996643726511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.283409123204332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2613395526438711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4268986248798559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9754232331271946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26869552898439747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16079836515696005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3749181879267808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0650604205638103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8412915763085224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4956166894613476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1926959176529714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2215116563670076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.139118907443565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471223645490868, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2422056060972035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6321003568963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5008497997983103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1443316267848913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7198843231208512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16628917865396117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1495959963480127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.143239225639687, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4265003337660906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4268986248798559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3702912944008887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0841491461212127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13189417186035618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7142506309419911, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7159513567474494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5148451121409832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.980965535401772, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.414674074798806, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.198621511166163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4141278950910227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3604308319681311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08080428545492246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6571797394717616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7198843231208512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8962340491275469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2755793796448482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10986250676135059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4268986248798559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13189417186035618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4554385112267832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3749181879267808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7119624878639863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5148451121409832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9862443170447945, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0330863852629881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.652579833388265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5207554051528833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0840363941021127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5785834490145555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.095368649816386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0724313309020427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30305997319636124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3004426631119277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5008497997983103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7480236886609255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8769976228891474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17404182850803732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7198843231208512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4674568499821168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0051699013765076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30954643888526434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3847347388134406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.777821055229318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5104949647176702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8227025225076913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48152970929628935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4268986248798559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3468509006082269, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1491617952112914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13189417186035618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.013044800019856848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3450923161177436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3749181879267808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.970177926225043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9759481346187076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5148451121409832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.471223645490868, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6295070369576676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6503391027111203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3957890832496769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5008497997983103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18684109640786373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3604308319681311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08080428545492246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3344455512494682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7198843231208512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0658830845365134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4674568499821168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1526669298690355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7527102115216773, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10755043530828778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0092592123769382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.857871120756578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3027786668984875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10652189610864271, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.85195539531713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5576592807417463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7895799045979159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0804544160778216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4022613094445306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6065690679471625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9106192664137505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8325989376887553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2698794876974062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4525577729009864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8901760217897028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.00313154624209, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17548011534713134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3007054855150518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7900127762233837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.736016023806184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10755043530828778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3236739588805075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.611261874259946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8174911002168728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7986459346621417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6511325662066967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.00313154624209, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8604933282350951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.346209245517336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8518907637363728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6234693786105132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.05218554155723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6065690679471625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4393511712159017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11276942149496177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9256976448883169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4138531545347872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6819813624240827, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.056299090728707646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3689750332609796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2271284595382266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.346209245517336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6065690679471625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4223611453482008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9463654735915492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.039950311945984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3342269670544922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.061926976646859, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29505975904465903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17822023308279356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0892763699572505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7893516685837253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9256976448883169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9463654735915492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6729647106849422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34467923962487235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7221003030288161, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3689750332609796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2255988580458053, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5000312224043288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2807932196085844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5436369089039106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9106192664137505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0852869509511323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4509803442287137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.00313154624209, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7962706442755361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3456945324771633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10755043530828778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.006323684783424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2715737501848348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2391931953960662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3813326544839557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.272173128583611, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.883317933894181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4123590304552387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6065690679471625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6524080522424692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.662546688693288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9366023368238577, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.00313154624209, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5097691889815152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05369545102937301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9256976448883169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.012545681848617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6069505727067025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3689750332609796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.00313154624209, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.346209245517336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9802894942162612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.027017393854671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7893516685837253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8016702287318225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9463654735915492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5494720791095067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3035250900338338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4370702550180508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4654249108704682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3689750332609796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5233741954291147, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38781442681183753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.222571093243666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5214258475898753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.051381798675613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9106192664137505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8888176859974484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6713935835101787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17469074894660452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.356482341751051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6681376750380065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27052974626025295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36298091466525634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6266839096928725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7077632323091014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0797788286085552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6649943276871799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36533260078286817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.629607840879969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5384555733879217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21917450567403907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9802894942162612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6651248132225507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8443760893040874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9256976448883169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3123449048287362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9737785987759243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11163790420467434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1560937327295138, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.346209245517336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1056135206080318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.660952308841705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3110445972519743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7893516685837253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9256976448883169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9463654735915492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.130127889462508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3554813092985524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1226363351464883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9384230754431577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4722558039500369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306527600153481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3059817187864542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10755043530828778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9256976448883169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3035250900338338, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3008098908265261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5471225368790611, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3115531182712704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8471567847162804, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6570125087837979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8162802587640299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2157002854909664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6065690679471625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9106192664137505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4090342570051022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1283050396542653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6785286666341546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.26006697124227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5538518691114234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49279912462206266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6464879227922121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1045792223000466, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9771181291901363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6392437288914151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.938582856144106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9193432594039472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2162337784738626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.319901483643388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34242435751766953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4952043157833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.026703225174364686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.019525715421065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9771181291901363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4814724351340458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6564417463856982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08860224686466682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.817458443006594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8821400647213706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.063067922586977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.752226894439633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3602401791188581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3927093361257321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07049067293489308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3370585591586837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1297020152361437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20122326595410178, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1189745655153933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.700281991452388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8448828680355925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7127609458676798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6209831238223015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7741810410860741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03184559256557965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40520712176689944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4106960894053099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3370585591586837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5007336960370619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.221954329175092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3226602097810032, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.131858125838343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.700281991452388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6708913295801526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37069031306031675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29724289452428787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.212800851120746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6708913295801526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12306732258342579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2961030596381591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0747660247405924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.779303149586989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.786718971468634, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131277199839412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9375954135764708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.679218678699168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26807735693510604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.317958172250795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3950841383703906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4952043157833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7978731265405361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8004935972781821, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3319131991109603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3370585591586837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8000750793515095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5935591619361741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0851987790627975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6708913295801526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0661109486946518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.979725133048576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6940021460993924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6392437288914151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2728884849190878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.938582856144106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9193432594039472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9937738419374118, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5927265870733116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0436326005845264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33463962866851493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5973300117119311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3370585591586837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8000750793515095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.221954329175092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4782837039689338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1879399418109049, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.700281991452388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6708913295801526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4758705904470123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7309344439892389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4335071950241214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46647688984987745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.569732544685888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1189745655153933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.700281991452388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20093543364857336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7978731265405361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7712805607333273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9771181291901363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6392437288914151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2328274807254558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3557704768215243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07716023882317127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4106119588217454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.060270770516575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1440702324906662, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6788008116377344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8384739515331887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04823230852023047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6083976229303305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29724289452428787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22032586000403365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2460736065051043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05912560760447502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0421827296701858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4952043157833463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6708913295801526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5455423406615558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20774965171147, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351760059186367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0781742319997498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9794089594889879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4699032099548682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5285838733032542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1062777864656153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.726145302919843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0647705222981818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4355903718495833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7388469281140085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.630445150654732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2820968179070533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4807235112777142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0399220733936652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7128735099586369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.956057774747807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4699032099548682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8813962327407813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8082748879885218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0737781175991739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.916197390385181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.726145302919843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17940059476411663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.630445150654732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1448995736002903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9328758418130643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18646622745525177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0399220733936652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7128735099586369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.956057774747807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4699032099548682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8813962327407813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8082748879885218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0737781175991739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.916197390385181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0747514115175736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6268703276023693, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0193627498057034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4807235112777142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1377515588506964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0781742319997498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.956057774747807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6998602786976303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32659442690321977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1659627433561757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.916197390385181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.726145302919843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1743697880587005, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.630445150654732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351760059186367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2782876194473614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0399220733936652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7128735099586369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0508161593449443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.840206624131806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8813962327407813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8082748879885218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7851788599331306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.916197390385181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.726145302919843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3260309874507232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6375742937769414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29536551124006255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.773808982523408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0781742319997498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8075209296008887, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4699032099548682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.741261838094881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1062777864656153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.726145302919843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.522193393739184, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5640117911970379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2813007114618504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.351760059186367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8864450692866432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.392600393688481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0781742319997498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9794089594889879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3878377594381452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5285838733032542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2968334336655207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8147895759633559, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1062777864656153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9408832712753423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4890244634594563, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4024541181978399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.637883393216629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5742994565179418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35621433980534356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1591781709237896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.004981170414993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3188470206829748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13424759474137848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5019054527385123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1832696684643422, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.48834441694376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6731143734618787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1721998049665595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.018367198627932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3505684335187781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8450371956288534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0376684982930013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6033222196701369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5268477640680302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8975393256094157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.559284442095688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1419372268123267, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25758714811015926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9225037187562313, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4073555987031696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7424274128351995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7343549088011626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2218821276259001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06820178944922319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4401805606999571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3283494187866351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0864801959621051, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1245486871797552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8063823874279824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5113538747904394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25518120817161205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.838509144866705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9292481811593094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.705647614379825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7188098323805764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2219166025064217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7411310356573506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9338894428145755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0986765162753103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.998578081598401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011446150861598572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6419557340322748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.138684019731156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20234290356150497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5555093138337321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6360927775837462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9857900048344628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31897260073709466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0347830415899675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1469430060187022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.388765535754244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11399685077000798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6346333633634005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5260460650011209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3056299580270525, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.698348963865161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2867217291574164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47625642373283705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.009058150503292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6114451709751818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24188326242613123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8898379692890708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9876120780740564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0097490643123914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.170429152959403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26794835148511775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.521180806512302, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12222922908842962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8557350063745737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45746918793039865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2829133387571425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.878321055229396, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7269994418067007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8478686901111363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4517956779183401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2804833787336978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23960604070381386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0482149284148115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03132838517852504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1753515372543397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9399221944557195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.508259458585736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9273169670140706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4851752727718508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35811387482925305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4854652847298738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.256774603303881, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5842495575894461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6264221188143935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.798214651993326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6227411135694476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41028750193409746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04948701739180017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4674828196823375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7464212412132627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6563545649542948, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5720431358461295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480235999302872, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.639432135111377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20582148039653073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3084359709698954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16702734995511237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8897299363565588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2491965816238393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3239490067537547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.008076367422095443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0312228543425437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20582148039653073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06142451834480614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16702734995511237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16432100907561842, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4356562226956411, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.745715040547356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.239950399597401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3764878672544031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08669131536982547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11829701795823164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9827055877438584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.093659023066956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25093031062040916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5374069881215467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3222490604277404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44657884951921845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2054967798901686, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20582148039653073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23797072352245374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16702734995511237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8951075238682387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3220826921501818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1694789560922947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2441576246180361, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9188596029268814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13033148573560882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3874494489996263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39250455628685943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.453212240527153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.660826477592046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9094939423333644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1270046442449912, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5773053590026072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7282582294541479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.264184908427589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20582148039653073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6500253770007839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16702734995511237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9332910770830654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3473347619803695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4889128201336566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3252777533964208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4564217284927662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5970618627838502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8682928359030342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2057152082678521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583835207406171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1193036859183148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6223503335793326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.120031574664246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8953211462297541, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8273231496554092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4813899113184086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16970212528163797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20582148039653073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16702734995511237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4356038153229311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.334663361660255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5019424404615942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23534629790370332, enabled: true}
species:
  - id: 47
    best_fitness: 10
    last_improved: 40
    created: 38
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909]
    representative:
      id: 9803
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1761687405807007, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7036598209381648, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.43867006979384493, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6331853945083237, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.45212237194312005, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.6123846412424054, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.4713725222001726, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.935611736891233, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.009952231551247331, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.484993088172387, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3734818115813764, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.432684306864239, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.05325649277947863, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4347790002266239, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8303192630234695, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.45937084228352604, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.474873852134639, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0693524711862223, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 84
    created: 75
    members: [9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9979]
    representative:
      id: 9821
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.869590030968958, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0812557936889906, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6015030641661563, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -6.2009223362162915, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3049248299622365, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0993364120022078, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.554530222325292, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.030792403246627697, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.84738219867997, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7339728532410146, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.20954969340939877, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3272513459933495, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.02091619131472494, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.8788441776575864, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 111
    best_fitness: 10
    last_improved: 94
    created: 81
    members: [9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931]
    representative:
      id: 9829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.05444036963914689, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.06212992276046911, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.798823189934291, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1153467402828596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0351138710022239, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8385751967700574, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.42822576125325607, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0749721824628775, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5322468019511379, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3976453731993525, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3137308404368706, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.089174472893998, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4022884865263003, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8564789339610481, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7718871871822884, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.4149283102440644, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.183406892049582, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8711103871956787, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.7612020154657086, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9048856199270849, enabled: true}
  - id: 115
    best_fitness: 10
    last_improved: 90
    created: 84
    members: [9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9965, 9966, 9967, 9968, 9969, 9970, 9971]
    representative:
      id: 9847
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.13363649730161625, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4982633108202698, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6812947472931028, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.733458348162881, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6357295480687343, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2820968179070533, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7580930574481883, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6809708793323337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5258796398481672, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.10755043530828778, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.956057774747807, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.9463654735915492, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1987001388682823, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4825086220040096, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5777070685226233, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.780582663305204, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.41447931219658085, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7494300254327261, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2564964698026435, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2817721164278508, enabled: true}
  - id: 120
    best_fitness: 10
    last_improved: 87
    created: 85
    members: [9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9992, 9993]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7544308771322042, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.987961942797984, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6893598589494601, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.0004013492310104283, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.35599546205009536, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0113876645632442, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8926283724599814, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1459439248653847, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.727562907361651, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.39405809155983457, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.03251103378561679, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.1189745655153933, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3331900777560475, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.700281991452388, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.39241332792701716, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7978731265405361, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 138
    best_fitness: 5.623810658000376
    last_improved: 98
    created: 98
    members: [9972, 9973, 9974, 9975, 9976, 9977, 9978, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990]
    representative:
      id: 9818
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8999651129319113, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.869590030968958, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6056302288548905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.005168085254804, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7659380242645013, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0920522241970142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2573836227800099, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4575624591174032, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.12422825266623094, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4308117920242203, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9691412801925767, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9255205222415492, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7138408477899997, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.672236714692799, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8723906872632865, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7437168363231339, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7159885942773792, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1950568325156602, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8964328001236779, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9915191735950024, enabled: true}
  - id: 139
    best_fitness: 2.411332731410392
    last_improved: 98
    created: 98
    members: [9991, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9891
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3710020468501825, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.17220446001722323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9679414339550707, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.152688632833336, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.20582148039653073, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1367200977994395, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.16702734995511237, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7944674157637395, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6484979540934823, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3570306486803254, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6268437894391243, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4918747235895484, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.10331130484969984, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.869016011721646, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.027961069543121136, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3265644440607953, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.13038874377869347, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3520275144798798, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7586540784144858, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8806470045935546, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 336
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347978305315745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13195319924081717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21938488108245102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763904640295883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20125873461768995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3199035979209477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28456215578265304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7434416655069231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05684398159840784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47900652113163933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9417818394143587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7368596004662358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03866755432028879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09350891239778569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16106295528371883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5762760460943347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9008656203613381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9561483754617932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10598363137593725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7627309569953862, enabled: true}
history:
  - [0, 0.002245318478552967, 2.2453254698992332e-05, 0.00022340636082074939, 0, 5, 4, 6, 20, 0]
  - [1, 0.005802696575057251, 9.574337218024811e-05, 0.0006208187592314403, 0, 149, 6, 6, 20, 0]
  - [2, 8.002244892333254, 0.22161486667609537, 1.1951806031932601, 0, 222, 7, 6, 20, 0]
  - [3, 10, 0.7434673482886339, 2.074485571318282, 0, 336, 7, 6, 20, 0]
  - [4, 10, 0.5426336396808303, 1.574266429263284, 0, 400, 6, 6, 20, 0]
  - [5, 10, 0.8450762196523788, 1.9403409979463324, 0, 500, 2, 6, 20, 0]
  - [6, 10, 0.8330655106087762, 2.060634586489675, 0, 637, 3, 6, 20, 0]
  - [7, 10, 1.042970222786042, 2.162370835546158, 0, 721, 3, 6, 20.01, 0.01]
  - [8, 10, 1.244648072950757, 2.2512395238691094, 0, 800, 3, 6, 20.03, 0.03]
  - [9, 10, 0.6374039084271665, 1.7394164413543285, 0, 900, 5, 6, 20.01, 0.01]
  - [10, 10, 1.0229245164827807, 2.1384771152798137, 0, 1000, 4, 6, 20.01, 0.01]
  - [11, 10, 1.066366806204642, 2.232313603463244, 0, 1155, 7, 6, 20.01, 0.01]
  - [12, 10, 1.5570953963396716, 2.658334649194734, 0, 1200, 5, 6, 20, 0]
  - [13, 10, 1.0063211328833228, 2.3508763684902707, 0, 1303, 5, 6, 20, 0]
  - [14, 10, 1.1415211869475492, 2.4017797790057447, 0, 1425, 5, 6, 20, 0]
  - [15, 10, 1.1961124927257363, 2.285638725512583, 0, 1524, 6, 6, 20, 0]
  - [16, 10, 0.9025892177890527, 2.2682649437062, 0, 1613, 7, 6, 20, 0]
  - [17, 10, 1.3745710877269297, 2.705087513225541, 0, 1720, 7, 6, 20, 0]
  - [18, 10, 1.3364775964356495, 2.496401680685859, 0, 1817, 9, 6, 20.01, 0.01]
  - [19, 10, 1.5421590763672273, 3.0115264729524527, 0, 1900, 6, 6, 20, 0]
  - [20, 10, 1.4905999889045896, 2.626151495678655, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 1.276157771213526, 2.602102061043685, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 0.9812895781215214, 2.230926299505064, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 1.509001019126779, 2.6575518899588957, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 1.5579978916330188, 2.6938361988281363, 0, 2400, 8, 6, 20.01, 0.01]
  - [25, 10, 1.5872496358842907, 2.6667171818285738, 0, 2500, 8, 6, 19.96, 0.03]
  - [26, 10, 1.4854701388621623, 2.4604894147073004, 0, 2600, 8, 6, 19.82, 0]
  - [27, 10, 2.034312835174812, 3.0480209521003494, 0, 2700, 7, 6, 19.9, 0]
  - [28, 10, 1.5699926860977496, 2.64670468914391, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.3441783072770912, 2.362410793352791, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.5515047664182218, 2.8940034911295425, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 1.7267916864942208, 3.1131988417601577, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.5599827860545803, 2.9866967547401737, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.6667764800255853, 3.0287449429130087, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 1.5287376842443703, 2.8818947013661624, 0, 3400, 9, 6, 20, 0]
  - [35, 10, 1.6593989067346007, 2.7861009919682065, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 1.7484801640482441, 2.880737203366211, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 2.2644012491208043, 3.3104084485986984, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.9286040280958512, 3.005027643474611, 0, 3800, 9, 6, 20.02, 0.02]
  - [39, 10, 1.9935835785292269, 2.96246062457362, 0, 3900, 8, 6, 19.94, 0.03]
  - [40, 10, 1.409050279677999, 2.461370055340017, 0, 4000, 10, 6, 19.97, 0.01]
  - [41, 10, 1.2903460232285409, 2.4032453321484324, 0, 4100, 8, 6, 20.01, 0.01]
  - [42, 10, 1.6071835782986046, 2.715612133358855, 0, 4200, 12, 6, 20, 0]
  - [43, 10, 1.831309536617529, 3.1475187630470525, 0, 4300, 13, 6, 20, 0]
  - [44, 10, 2.192486559635197, 3.22734225016697, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 1.8744889662216235, 3.100072330322, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 1.9258881856822894, 3.0278849070134464, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 1.519002206962279, 2.7616978265330405, 0, 4718, 5, 6, 20, 0]
  - [48, 10, 1.626544271044659, 2.840746602734629, 0, 4820, 6, 6, 20, 0]
  - [49, 10, 1.5659840209268092, 2.8785909016496336, 0, 4926, 8, 6, 20.01, 0.01]
  - [50, 10, 1.6716852906559334, 2.787649053983742, 0, 5012, 10, 6, 20, 0.04]
  - [51, 10, 1.9980518436926247, 3.110730555468653, 0, 5114, 8, 6, 20.01, 0.01]
  - [52, 10, 1.8958591016953315, 2.867019481255218, 0, 5219, 8, 6, 20, 0]
  - [53, 10, 1.560443464238189, 2.794300131753948, 0, 5310, 9, 6, 20, 0]
  - [54, 10, 1.535736453871784, 2.7411598791440257, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.4714505871004255, 2.519172749130187, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 2.082393870029003, 3.388062574333678, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 1.7101593082228137, 3.081218990004111, 0, 5700, 4, 6, 20, 0]
  - [58, 10, 1.9318019806822064, 2.983511251531442, 0, 5800, 5, 6, 20, 0]
  - [59, 10, 1.8118824414890957, 3.0161680435884652, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 2.11301945684101, 2.930750282349415, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 1.7188263396047676, 2.7789181573244326, 0, 6100, 5, 6, 20, 0]
  - [62, 10, 1.8157763425438103, 2.7473269901672257, 0, 6200, 5, 6, 20, 0]
  - [63, 10, 1.5078414960054998, 2.5813875684071257, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 2.0951400942099143, 3.147843902206435, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 1.4424198665090093, 2.8235265590563143, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 1.677319562639846, 2.465481183988806, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 1.813058503686045, 2.5714555636890024, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 1.6258664342628537, 2.640207660827719, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.560082765429564, 2.5978386740819714, 0, 6900, 6, 6, 20, 0]
  - [70, 10, 1.8125726704468814, 2.756946987580447, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.450995974514029, 2.707922860338039, 0, 7100, 5, 6, 20, 0]
  - [72, 10, 2.3648022715887995, 3.4500716693270377, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 2.23402231953425, 3.3237504230157593, 0, 7300, 8, 6, 20, 0]
  - [74, 10, 1.9562653794705853, 3.0087055168989543, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 2.409855994693899, 3.3018991600482797, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 2.251485270322872, 3.1756437162104088, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 1.6062652189972568, 2.7642721875772756, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 1.9377791304444512, 3.021296164656462, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 2.1212502371813, 3.122041530725509, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.2769436446976508, 2.3348646232012586, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 2.0500698651453986, 2.8502540014276767, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 2.3988663040223583, 3.179565755024032, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 2.3044338862416707, 2.972600798623513, 0, 8300, 8, 6, 20.01, 0.01]
  - [84, 10, 2.6125350424080613, 3.4079335545775042, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 2.464628372007048, 3.279910794424965, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 1.9837362262149332, 3.1277041169813695, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 2.2307548030325752, 3.2553409647319427, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.502177429214538, 3.2502096197137345, 0, 8800, 10, 6, 20.01, 0.01]
  - [89, 10, 2.4976129944094256, 3.2928256089488435, 0, 8904, 8, 6, 20.01, 0.01]
  - [90, 10, 1.9918874955944392, 3.0651419998946547, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 2.1879909095040646, 2.924337510964331, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 2.1031282007656493, 3.1027273596332816, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 2.4892201590026786, 3.467933552713503, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 2.2261879850642328, 3.2424823517811503, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 2.0085922430897787, 3.297045940849454, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 2.6255831825368388, 3.886216873682172, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 2.0403959623447148, 3.176850167719078, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 2.1551896145982044, 3.1749738150124753, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 7178399dbaf9e274
