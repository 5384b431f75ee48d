taugait_checkpoint: 1
generation: 77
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

rng: 15744726225175214249 6562976335397873479 322986936914263555 8641105465362815976 12838158458934773441 7626538166711197327 13554013289545327017 16556678312558194519 5695020991124257039 15480894316083975183 12206917706728116890 3041108343839269813 6145446489323690398 16508119760963826260 3507423713027937381 9316100954664731618 3903735862477035820 1354279089293578806 12564315819601011320 6566834150835750513 15168611409134081195 11016555728555796471 6839691824701165511 14007692946548733360 3623504628026376612 15848227400825937242 6652254405950537191 9055342024262199541 2050618799103048650 6727583698367292927 12944670567261511517 11934828175879236915 15340203305441720861 5513249770016016364 4416642345947235621 4219423423691141771 7843586494989191463 13629559389355564854 18086728196933543008 14719312346243112867 5259344116788954740 14959931969368221327 13322770583950498038 45069418806741385 9524506846820235885 11281480438055597268 469774935919761282 572809529759218877 4081479129019791674 1738741843492532252 6465922115970557364 11004031379391656482 4526786126919419036 837199864784282641 6659704826966435041 4798171407858791869 18125978571845801246 14971182894667248114 2651961332413157743 12903745060879669866 15754015617112412696 7731236184082169279 12815343475654928424 12370557705243654788 11642826893981054474 1027434365084281169 9603514520448548135 1357072221350128991 15012897324181350421 73885626640408150 2720626529318219809 11060781761652364445 12320373396075230933 4141587665844322931 1432368490764943522 14699650134253103619 9956651132437450265 4808572404917363576 15275699379412638876 17242506276243024687 16348675295858448462 2184504705381326334 17497016208760973177 14506416499768054539 12278384233258278523 15341991711686883786 4080594538582429293 16774690608364216623 14326472278499136984 8400451038381577475 17987625430219690355 14738784524716584696 10798360732306970134 17960537873345848907 8978422513818358341 10931322020318811711 6172499509421803608 2710525745261534435 11958284812002984982 6867251412864762825 9652478823439865077 8572480350294232531 393766669583119125 15967048219876645814 7302988460676821382 3383249216055327236 13470224786166495803 9127662737720195054 3266710854799325680 15879285558944698964 4765754269096716873 12126488174362508120 2882712966802101290 14405113292226479535 15594258737210179765 6355841412925913009 9777556174797910038 15762219408621914075 2369575322867676017 6301597055397302420 6816324073029265058 1988034736101748605 12756107061934095654 2329624347594981675 7019192839220637293 5106580011764280939 15370434151112787676 13619611386662670956 1416189260837702255 13151466082496236641 16916324485267512981 11039230240264634036 14025669930864872456 13932491764106748944 1903185872852212086 4587093283788254216 11223300060473581619 15871267545868146016 10456874283789537492 16230751370593609278 16137821188652137567 5158484275705063402 2097613029188933941 5361168599390673048 17355559503800722360 2356022477957894806 3027880021322133158 11727252904495465888 9448023635274623934 542075154300814294 1100908022040130200 5952985480969632787 17843433201330236106 5552794389000507678 10188171206778659278 3174758486321363708 296960765563642355 12605332127176254242 7802415406423973787 9021487121940580258 14562025367488256000 14114329205870060473 1943316095636835958 14806196823184413783 10000307575784403123 11530502377155171325 15399526614772712508 5810460724697321648 11330156211758464235 1374234316649581169 8577830333099248790 11464325468932906513 16509736823791246203 5702538209279816704 5139042198655205005 5710837515004831956 7796130178740761171 16499417394269919657 18351621111674989426 7384974682916779157 8009077959211749272 1489021972896762116 6502111957979398135 12797003352215445717 521513858480910640 14708885166298307578 2895964372868125839 15650803420812635648 4081115282497646562 3026066023760597017 10381096857751113859 17854668528340276739 3613872853202665634 12626293067964175732 5036802242606161021 17709591423200084351 1233712740047858479 11580221059652957555 412278635410471831 12992829698184614026 7441925944503667555 14613182447896508265 1105808368214759714 15250992214478581667 7386932749989653558 7920853173618861195 15667726299893964706 6134348462107772092 3345455453966248911 144976649753748269 540619015829367491 17721002142397583511 5898615974490559488 14749166936552817354 8346923696808450707 2214784648522816199 7897525049069577971 3475840780944008406 11362399265584360300 10147194213695452785 7066213421015680475 5255975178749027531 16024617186911533703 15152840596713417953 1538174375451399352 2802477677689743968 1456373731591228631 3773110817788871908 11586957021194528738 16035412208119754020 6727436659713959576 3615234661799479879 12332897060787866759 1809748590010033289 11622085719003646869 11350708698614760810 5649469366263143619 5527443202918181439 9828095395731345362 5100120953076866976 10485471857931485216 9183128522086405893 2407742326723810542 11224579008797502044 907003488913924956 6766416379944268185 7429948018228968357 5613614048369831595 10856332581574107380 442851185240516190 14817549517663335240 12214262127952842262 11497354872171082263 9665270339844846541 2347537153190082925 5185481019872488926 15184581693596460884 16187132331785254570 4984213887000830279 8798356005125341178 17874981549785612299 4830789676612390959 17395488069201239774 4741193345862686119 11727532830297628215 9223513496899972987 7309263442060784497 10825182681536719826 18005058419918486129 14092749992111655080 9340526510583630247 7070171417411044950 8426537366679194237 13637838854810979998 6844715874958976535 5410621303902875649 14075620956477382036 9404172484374744591 12536852985582493250 2098482251578654399 17202548004190355326 9583659870237640288 16325042106069649719 12189406128925453085 14540603514680277390 17304581940987065703 8381285218099369130 14300685939539135944 2183012835724444456 8415230298160744520 16213021875573937425 754674369779417158 9503649680294052881 33519975778489901 11621331249861692383 5921611281157383377 14422259366333176501 11662649962580405108 1919822057303150547 14910180896248947414 1808547516820047165 5945536978696588779 4234115405877835247 12302324577613068070 2692847461357643813 3412113817686964470 5198082280230122796 8189255419343110386 4034914766475214586 16826608134726294105 12425627478195969705 15939062862117166913 307
next_genome_id: 7800
next_species_id: 139
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 6, 23], [11, 7, 25]]
  splits: [[1, 6, 10], [3, 7, 11], [4, 6, 9]]
genomes:
  - id: 7700
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7701
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.00054366252596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8415377279278013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0131185721781713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.820991552216069, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3032543157066752, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7702
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.316253792570407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6159745179523708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2437555288706554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8729883767908886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7703
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.299224604785461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5789815385148721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.033721707213005825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1893770628253287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18602628704692936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7242468551834614, enabled: true}
  - id: 7704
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.839284924657595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6893755609250936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.206005402974546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.463969512427194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.220004859597712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.006038425034871134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1705175442102695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42591841969424116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6036535463186243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2037387599879001, enabled: true}
  - id: 7705
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3145485287062462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.785594534524357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.087246549759817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12833576484565762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.463969512427194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7230651475563006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.150707317963808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4646894763818952, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7706
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.01074640825098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4715810703305169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7848250946311297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3221621743231289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.395709625732075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.150707317963808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2158275195701203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6624285398190715, enabled: true}
  - id: 7707
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5468068451331816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.785594534524357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.076546163452764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.463969512427194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04306692905409917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.311270180925842, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11577700007400782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6624285398190715, enabled: true}
  - id: 7708
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7575390158176005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0784978211138467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.463969512427194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23719975655406017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7709
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5853689349648423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.496471523581836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5165423370095271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21102501964314846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7710
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.286260850083282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7293622008028913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.235312395909074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6842879552001989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.390237336121908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1217980724683348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14362852636237378, enabled: true}
  - id: 7711
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3473045402804469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.457745041698531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5305155681292946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6972605901395573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45129454386719825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.600264261530248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8679115342991297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8890122181861573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12003974537539909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.029219343889244603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3664894109046151, enabled: true}
  - id: 7712
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6771156915823777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16652211847628032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40012966270294936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.609494461775465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1749194869507433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.106214831551077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4443262528893286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4792417934703915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7713
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3473045402804469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7080772327745468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5225271606630988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6753281729822826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.395709625732075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5421434866594538, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.150707317963808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23750979156433133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6624285398190715, enabled: true}
  - id: 7714
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42048666956921743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9190216066935402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4745719256532885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1351860181201944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.855669853079013, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0003619280271017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4963805449413568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7715
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7773784972088843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38141090791035304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.21532719219247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.64438699549903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.48766831759227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5003866340775935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05514845139563501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7716
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45947407976595045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7078598078981071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.22396480124568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5487999887788577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7029138915709074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7717
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3473045402804469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.01074640825098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7956089823814825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0555268025150748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45129454386719825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5153737400179488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5440845284328992, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606871417174839, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.395709625732075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.150707317963808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019803869011067482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5460366555046261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2158275195701203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4431716167359228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6624285398190715, enabled: true}
  - id: 7718
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3473045402804469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3123992293310185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20494960827173703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05845932933386955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2624192480074694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27175759274553957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15142476006774191, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5460366555046261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14871717604683599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29932391920869006, enabled: true}
  - id: 7719
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.272349071056867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3703594983034662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5419666657224732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.51857647233844, enabled: true}
  - id: 7720
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3473045402804469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.01074640825098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.785594534524357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.018168886593506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288244632006823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10987873523174757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2864892901715617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.021504609972899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.150707317963808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11577700007400782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3692370617258443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2158275195701203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6624285398190715, enabled: true}
  - id: 7721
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6700496140063273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7514809632817605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9102694484453684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.463969512427194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30972552760507094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1090541513290466, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47759574527547255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6917233349969568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21051738424783734, enabled: true}
  - id: 7722
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23837956908807678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5969608476428674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7723
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3473045402804469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.22203931156187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8900701140382761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9713407200733912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45129454386719825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6683468477786634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.395709625732075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5027975714555497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6383408533026325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.150707317963808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8314698412598798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5460366555046261, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2158275195701203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4306916568238941, enabled: true}
  - id: 7724
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.988473205294097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9141466735397745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7725
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8913342356672108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7076052196787885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11577700007400782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9565351093914456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7726
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5704385304014181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7012473222148494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2019129563362767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.022467727965805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.76537890930713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005318036471607446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7727
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5487510260020629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.152647723426057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7515158398866788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.913096214652473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.463969512427194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1505288489870655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7728
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4142544885003687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21167268491236013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6855608015191261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7323538374697276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.463969512427194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.134321000857765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7729
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.116315096082336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5760864409553155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.656572965024905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.463969512427194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6268157894997304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8121707870478905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2695348391448884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5401240644501366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4200294498343383, enabled: true}
  - id: 7730
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39998003608407506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1527068784988885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10684415560139415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7712037148903483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5343374481371623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.150707317963808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11577700007400782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8361516021000858, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7592583549946106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9517326167413741, enabled: true}
  - id: 7731
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.354632061281338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6158025986865563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03057961028259476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7732
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.354632061281338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.473143790391438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02353358778537018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5030233262624118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.30053034388451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0983534668009858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9844224037245816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7654743932090274, enabled: true}
  - id: 7733
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4012398923520157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0579325721713695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3001538294177032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7919401113499147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.89067331813823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9790714798593022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.756666982486374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0356875017030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.855816120535052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7734
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4343176639780677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.046741633630232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6781158923120851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1670707599218146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2990577192344599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6157430599976876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19784767334372882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4867604948794007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8002977633494682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0039889938834676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5852221221930318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7735
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20618087407292007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1990534924522667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6158025986865563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6781158923120851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1670707599218146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6157430599976876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1044837447033906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.73922349830073, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4867604948794007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.449135205155245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2799661883620528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5852221221930318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8209567740238675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5817487873587613, enabled: true}
  - id: 7736
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7142726572033684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4507522596031286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6158025986865563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6840192148381181, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03057961028259476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.4330130335542925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.363582972763055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7737
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2552431486602353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6158025986865563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03057961028259476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3317336605545784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5876237381466414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2170437711283177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4105783870570788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7738
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.354632061281338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6158025986865563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03057961028259476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08877333744037974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.891402581099943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2519572438872923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.868502911866634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8212309197304763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2793313240192763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7739
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1990534924522667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.788884036682156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.976981407785058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1360429716756277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.326411937458342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08735388496808083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0983534668009858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9844224037245816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1695929634097597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0832361545888194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27143349522144944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.630386492283511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9463204644066135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42584827236704537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4050579577806905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35161962434513094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7654743932090274, enabled: true}
  - id: 7740
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6203556612687643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1990534924522667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0579325721713695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8381194722254945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9499993465311019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7919401113499147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6157430599976876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9790714798593022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4867604948794007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7909891099066917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8548307269238811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004390219653285954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7741
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1990534924522667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.219790288681518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1670707599218146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.705611513482144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08735388496808083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6521885571857313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45648513095969867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4867604948794007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.386575253101139, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5506657371214975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0406118049507707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6238041841723673, enabled: true}
  - id: 7742
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4980053337261865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.10686358581092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0579325721713695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17224276719707488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7919401113499147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7906998953066375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.756666982486374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.713917396418869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.855816120535052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9393905126678872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2872886492455944, enabled: true}
  - id: 7743
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4012398923520157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0579325721713695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6893767140630933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20447738004011073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9790714798593022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5545848419567374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4867604948794007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7769800870888761, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5105355006472465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4083333441493494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38380414086697295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9717068291569464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7744
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.208778178460193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6158025986865563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6781158923120851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4261956539549022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.269087305798581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6521885571857313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8957037506748537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4867604948794007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1355765083536226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5390620658705383, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8002977633494682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5852221221930318, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34499548220784065, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7745
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1990534924522667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6723227132689114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6936078502150909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08735388496808083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7674378217601963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3377943273686432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26316735618274234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1141879766103093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7654743932090274, enabled: true}
  - id: 7746
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16221245052138877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1990534924522667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.788884036682156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33757069305001974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04452456977257857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1360429716756277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6069710823740357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0983534668009858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9844224037245816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1695929634097597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0832361545888194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9871161601036176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7307542475561862, enabled: true}
  - id: 7747
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.981075767313335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0215635785455204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6848532623293913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9350754295739199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6518734511850073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8416876565044874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.853526234844209, enabled: true}
  - id: 7748
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.690508586477468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6416432336331854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8530838657400177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23706574328846491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.981075767313335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0215635785455204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6848532623293913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8189449271863536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9350754295739199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6518734511850073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8416876565044874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.853526234844209, enabled: true}
  - id: 7749
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0112997298795996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1373361091020179, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12636343439639097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8019465374715975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0351975166192329, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7750
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0112997298795996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.00928448913116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12636343439639097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38928509208418105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8068318566755995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7751
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9912420993903674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18301396917812918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9019905886427942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3855592883650551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7752
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09639952573687255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6445733783936111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36637769553870414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0823987396594672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7753
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6542538430645317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4564444123799008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.011797952780804977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3060975758048291, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6968408219213083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7754
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2631794716564246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083489162779072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.131090289394293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5833410717622112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1042706619606502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9938344696031884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7755
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47283149714092015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.907542373712015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4983479898995019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20442124405472017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.981075767313335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6864035669217943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6848532623293913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1897605236135966, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.964838103843113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.828975594357953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6518734511850073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8416876565044874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.104404681021091, enabled: true}
  - id: 7756
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20759810482853047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4371070745696578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2089423350725195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1445320913690415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3248128145418373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3390464471455407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7757
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.247410054238653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07421566364768539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3176475786473312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41633210989241887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.282309073091623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7758
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0607632560248836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0112997298795996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1277935857941337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3271345101456259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3548707498341166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5908273066530512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.119419612671296, enabled: true}
  - id: 7759
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6955236399641552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3498670592625182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6522471470059701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6858332895946102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.054392684056956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7760
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.131090289394293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8540858015817816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9750081415880285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3033813588160248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9938344696031884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7761
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7842086340747582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5086999910057142, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8495425149136144, enabled: true}
  - id: 7762
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.057300725800172314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1002554455192735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2813537766579278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6071077569055195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9469094527461712, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.496276580355714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5489282882064542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7763
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3053793654393178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12636343439639097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6505424327103244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7073670282907136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46612462631966023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2773423869778433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29128696174778035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7764
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06433536398681275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6081849159849972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09615458166887214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3531930840130326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7135963648173675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3811003607829364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.727807546843669, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.84272290051932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7765
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3553673549956353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4648369492758657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11007462643742472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3021587075037542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6071077569055195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6806576952293428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012802052777927564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.745932099534481, enabled: true}
  - id: 7766
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.09465746841883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.12267048497506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5767660486753854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8680229101393759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12636343439639097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2813733443986455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.105194262582696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.264618571266525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.017772094002130534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11586470957866501, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7767
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15355141526501034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.87222186080536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6858332895946102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6371361924977061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6071077569055195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7527954045799757, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0476008189547983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9281770197701646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9019905886427942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3390464471455407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7768
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.735327080686754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1002554455192735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13106180603074352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3746254309392454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5832824968411584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9019905886427942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.434016129059114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3390464471455407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.511029604417996, enabled: true}
  - id: 7769
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0112997298795996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15232107462565114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2515982993678103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5644635009837534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9397564430109264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24071965696753223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7770
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7786264978725321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.357963571794114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1667785009205311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1667934603260819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0215635785455204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8801151533060245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7352854556470136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.794389630816478, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8416876565044874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.304004140898516, enabled: true}
  - id: 7771
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47614841338961944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1254753158302807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9747768761033929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7160106199172076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1002554455192735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6071077569055195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9738350162659064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.702813291760125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4599550000320837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03156996764990361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.574230973699264, enabled: true}
  - id: 7772
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06560986763731746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7328892457482277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5774061537008102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36637769553870414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2756843453595053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7610045951262197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8893182145249612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7773
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5212571380257782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07829471354140222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6858332895946102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3317383270148062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6682380147182752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18304985307677923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3390464471455407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7774
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3511075256436442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8438099411613305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7295755654150833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.612251434333065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4450394369006002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06902824900697413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9811598166062017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4566933433755578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7775
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.469027132864838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8682174476383235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7631908911765795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114095813401463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2646865713007547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4549607967927705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2507060649940499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.72687668405984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23958105024480164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5578928853283267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48720998960814316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5271744335735582, enabled: true}
  - id: 7776
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7909111617012954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5321617436061232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.031935199938457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06070324337839095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.475614878476112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5595590835745925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13683124956766912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3545794516964502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4549607967927705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156087942992234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.72687668405984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8413975608954698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6513919014099139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2662989295752406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2468935597696997, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2836655116123723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6773584258788101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6786612249964981, enabled: true}
  - id: 7777
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9445695235412215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5119917438771489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7647278664352677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06070324337839095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5595590835745925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8117759799528614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9211809399752562, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.72687668405984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.009816137774772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1939573340556775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09370354344360651, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9315895279070235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2522786637117851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5614037459860723, enabled: true}
  - id: 7778
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.132919985217228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.469027132864838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2358067575631306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24064665328657556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7631908911765795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2332931388926087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2646865713007547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4549607967927705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2507060649940499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.72687668405984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23958105024480164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0108640643578364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3625640616189774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6366455650682266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5271744335735582, enabled: true}
  - id: 7779
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.469027132864838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8682174476383235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6853286437196845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7631908911765795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114095813401463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2646865713007547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4549607967927705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4852426782278877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.72687668405984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3963400923265086, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2522786637117851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7780
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.544784195541018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6340430566894453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.144315283133593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0870208842769795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0219449347299676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6295431303644579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8567297079719616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.838211304178981, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1620748358676471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13967702383027508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7781
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7909111617012954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1621942707040958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5464404880625603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7631908911765795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5595590835745925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13683124956766912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2864892901715617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2507060649940499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6962088560444277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0244605978802053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3185445877219997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8151291317642835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2468935597696997, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6257755543891206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27124165989632154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5614037459860723, enabled: true}
  - id: 7782
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.301032122814803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8682174476383235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5533113944333543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6690599482550743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4941614054484007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7117097740016167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1389528620969993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5880621993149363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5043936466711325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14170967551629488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7054316369600722, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2522786637117851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7783
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5656700673082351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.469027132864838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8682174476383235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17316329604024053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.4941614054484007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27524818455784694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2646865713007547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5113828576179804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2507060649940499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5066954484245327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.005156328385742509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1953437063166668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2750738900952131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5271744335735582, enabled: true}
  - id: 7784
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.685735208588597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8146196312565686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8821512102016966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114095813401463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2705879513007847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5880621993149363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.72687668405984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5469766955013002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9266408335717293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7385631478389927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48720998960814316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17334541330344955, enabled: true}
  - id: 7785
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3195600723538259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633633209766644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5666712160696677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49518111354046435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7786
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2791871067351429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1555332503057243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6852469203305352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26987322523399526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43063601553095265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1081072100484506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5686742581109581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12541412633031634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0228621160111944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3604179190394862, enabled: true}
  - id: 7787
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.389244408215282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27925440946326285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11546074388175001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11286987312255703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0378314257786485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4596963262369298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5676839591411864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.891337445376272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.720253196392074, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2913707543306443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12541412633031634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0615495880809036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5347229961205474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7788
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9032306323310095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22736554540122245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.154531677617974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4596963262369298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5676839591411864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.9571941163595703, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2445549874564215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2218046142739958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23313939817422502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12229608331040848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2352052638130413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7789
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7256554677875302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2716567301509738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.221486306485919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1081072100484506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3841014411576356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.017677184983311056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12541412633031634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5578928853283267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.24433428103874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4281123006344798, enabled: true}
  - id: 7790
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.661505195175066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33670714462534473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36740484752366753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633633209766644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.370129228261856, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8680862169255651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.70752578553639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49518111354046435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7791
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268477147550566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8157026008125615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2361972894563467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31171053971221174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.079312970480463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4363089193855393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4399840838694038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02178492121347686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2553030664016906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2750738900952131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7792
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6852469203305352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7916218858734285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1081072100484506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.535672531397257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0228621160111944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7793
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9653872804063033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3195600723538259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.129070207123461, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5355294242828348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.119794431387196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5666712160696677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49518111354046435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7794
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9725738095513203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6984902871073797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49580190495789356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7795
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9725738095513203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.153211447421836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11494613587378422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.762632800682034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6606855892230937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1807139162582958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3992481165677662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06254485178647626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.337379421696134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9000329538450844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082440909817526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05428450129589313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.523122700192154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04121153461040741, enabled: true}
  - id: 7796
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7201673936897568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673739751188726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5703776992499441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06292482998950763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.61469881180674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5413100747130366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3992481165677662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.062185134501751, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2597146540627444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082440909817526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5254714625571671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3925552650999644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04121153461040741, enabled: true}
  - id: 7797
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9725738095513203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673739751188726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.698542049531339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.61469881180674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5413100747130366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3992481165677662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.337379421696134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9000329538450844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082440909817526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6004545275532993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04121153461040741, enabled: true}
  - id: 7798
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9725738095513203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673739751188726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2543359360804218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3400883903848744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.61469881180674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5413100747130366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008345311596519522, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.337379421696134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.502729480167224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6860657576541491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5800686369978262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8568249556423155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04121153461040741, enabled: true}
  - id: 7799
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9725738095513203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673739751188726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.698542049531339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3669731256736736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2869427052415319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5413100747130366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3992481165677662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.337379421696134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4375796535663563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3888950327181457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4082440909817526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2946992919521719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44837672980668947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1637222881704363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33031630372652265, enabled: true}
species:
  - id: 63
    best_fitness: 10
    last_improved: 39
    created: 38
    members: [7700, 7701, 7702, 7703, 7704, 7705, 7706, 7707, 7708, 7709, 7710, 7711, 7712, 7713, 7714, 7715, 7716, 7718, 7719, 7720, 7721, 7722, 7723, 7724, 7725, 7726, 7727, 7728, 7729, 7730, 7775, 7776, 7779, 7782, 7785, 7789, 7790, 7791, 7792]
    representative:
      id: 7603
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5260458571702397, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6063011430296004, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.07486621296774532, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9503238351285628, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7781605741099735, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 97
    best_fitness: 10
    last_improved: 58
    created: 56
    members: [7795, 7796, 7797]
    representative:
      id: 7695
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9725738095513203, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.9673739751188726, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.698542049531339, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.352066005546905, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1129924366838184, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9640522347422997, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.61469881180674, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5413100747130366, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3992481165677662, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7847388624053706, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.18949129350477412, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.16210500012605233, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.2345789933308873, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4082440909817526, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5800686369978262, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5112731228173011, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.04121153461040741, enabled: true}
  - id: 105
    best_fitness: 10
    last_improved: 65
    created: 60
    members: [7731, 7732, 7733, 7735, 7736, 7737, 7738, 7739, 7740, 7741, 7742, 7744, 7745, 7746]
    representative:
      id: 7630
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.27780683161271874, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.354632061281338, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.6158025986865563, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.7997119316620305, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4740195016051625, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2319562705498619, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6157430599976876, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5262737210589893, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4025208040574098, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.112967289732901, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3187913288392409, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8763112253448733, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.954050427889894, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.048677577698786445, enabled: true}
  - id: 116
    best_fitness: 10
    last_improved: 67
    created: 65
    members: [7747, 7748, 7749, 7750, 7751, 7752, 7753, 7754, 7755, 7756, 7757, 7758, 7759, 7760, 7761, 7762, 7763, 7764, 7765, 7766, 7767, 7768, 7769, 7770, 7771, 7772, 7773, 7774]
    representative:
      id: 7652
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9388493454158998, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6357736018687978, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4825051867869527, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 127
    best_fitness: 10
    last_improved: 72
    created: 71
    members: [7777, 7778, 7780, 7783, 7784, 7786, 7787, 7788, 7793]
    representative:
      id: 7676
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.603265007426925, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3195600723538259, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6047979135233849, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6836961667903603, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.551451954443326, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.12541412633031634, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2352052638130413, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 135
    best_fitness: 3.128731690677351
    last_improved: 76
    created: 75
    members: [7794, 7798, 7799]
    representative:
      id: 7696
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9725738095513203, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.85956709067751, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.698542049531339, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9666304379845324, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1129924366838184, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.61469881180674, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5413100747130366, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3992481165677662, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7847388624053706, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.0357908999671035, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.29007570809901795, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.2345789933308873, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8695640955037043, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5887365281711843, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5800686369978262, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6861263769168332, enabled: true}
  - id: 136
    best_fitness: 0
    last_improved: 77
    created: 77
    members: [7717]
    representative:
      id: 7717
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3473045402804469, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.01074640825098, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.7956089823814825, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0555268025150748, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.45129454386719825, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5153737400179488, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5440845284328992, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2606871417174839, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.395709625732075, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.150707317963808, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.019803869011067482, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5460366555046261, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2158275195701203, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4431716167359228, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6624285398190715, enabled: true}
  - id: 137
    best_fitness: 0
    last_improved: 77
    created: 77
    members: [7734, 7743]
    representative:
      id: 7734
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4343176639780677, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.046741633630232, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6781158923120851, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1670707599218146, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2990577192344599, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6157430599976876, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.19784767334372882, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4867604948794007, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8002977633494682, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0039889938834676, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5852221221930318, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 138
    best_fitness: 0
    last_improved: 77
    created: 77
    members: [7781]
    representative:
      id: 7781
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.7909111617012954, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1621942707040958, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5464404880625603, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.7631908911765795, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5595590835745925, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.13683124956766912, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2864892901715617, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2507060649940499, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.6962088560444277, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.0244605978802053, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3185445877219997, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8151291317642835, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2468935597696997, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.6257755543891206, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.27124165989632154, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5614037459860723, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1131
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
history:
  - [0, 0.996850722406957, 0.010061335194037332, 0.0991793282110583, 0, 68, 4, 6, 20, 0]
  - [1, 1.8294266266746098, 0.04322702659400829, 0.22661483062142143, 0, 190, 6, 6, 20, 0]
  - [2, 1.8294266266746098, 0.0371111718654863, 0.20118783112090322, 0, 200, 7, 6, 20, 0]
  - [3, 4.0558342455350385, 0.11530722404474775, 0.4910573658266737, 0, 345, 5, 6, 20, 0]
  - [4, 4.0558342455350385, 0.1306830205556791, 0.5444263399153102, 0, 400, 2, 6, 20, 0]
  - [5, 4.0558342455350385, 0.18645643192173034, 0.6983358598836676, 0, 500, 1, 6, 20, 0]
  - [6, 4.0558342455350385, 0.15733402962210244, 0.5730618123495654, 0, 600, 1, 6, 20, 0]
  - [7, 6.6680553132926415, 0.2821738966534279, 1.0487317239555516, 0, 777, 3, 6, 20, 0]
  - [8, 6.6680553132926415, 0.34523587153249935, 1.1064858597080438, 0, 800, 5, 6, 20, 0]
  - [9, 6.6680553132926415, 0.24400646225245354, 0.8857376804833382, 0, 900, 6, 6, 20, 0]
  - [10, 9.170720959545596, 0.4045776692745184, 1.342261714607672, 0, 1093, 12, 6, 20, 0]
  - [11, 10, 0.7684935253306533, 1.9543962664204018, 0, 1131, 7, 6, 20, 0]
  - [12, 10, 1.3607587320238226, 2.480550178894415, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 1.2458788458332903, 2.475145461088435, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.6141857918686856, 1.7390413645643, 0, 1400, 5, 6, 20, 0]
  - [15, 10, 0.43740683566661254, 1.3694218608068545, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.8082634577596411, 1.7908956335744175, 0, 1600, 7, 6, 20, 0]
  - [17, 10, 1.216178707320352, 2.461887249519566, 0, 1718, 10, 6, 20, 0]
  - [18, 10, 1.1647614627297391, 2.354143313388302, 0, 1802, 3, 6, 20, 0]
  - [19, 10, 1.5247102994037471, 2.750097205752456, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 1.3277455884275893, 2.729030484472036, 0, 2000, 5, 6, 20, 0]
  - [21, 10, 1.0670778099463516, 2.362697714269788, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 0.9973403336237264, 2.196107447524666, 0, 2200, 5, 6, 20, 0]
  - [23, 10, 1.0240819092771567, 2.22839386588403, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 0.8209522809528014, 2.1095664906709457, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.9017044634904441, 2.266118859136838, 0, 2500, 10, 6, 20.01, 0.01]
  - [26, 10, 1.0930180361066262, 2.4780919017912937, 0, 2600, 10, 6, 20.09, 0.08]
  - [27, 10, 2.1235558543485356, 3.107699815693052, 0, 2700, 8, 6, 20.01, 0.01]
  - [28, 10, 1.1652715920614818, 2.6024053924319985, 0, 2800, 4, 6, 20, 0]
  - [29, 10, 1.7176171587356344, 3.0491517348199633, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 1.7001845952912717, 3.0197999887012354, 0, 3000, 3, 6, 20, 0]
  - [31, 10, 1.493176089236761, 2.9123100658700007, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 1.3596408749635922, 2.818129944684205, 0, 3200, 5, 6, 20.01, 0.01]
  - [33, 10, 1.671630009757757, 2.9251060769842385, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 1.536351412954884, 2.8722820395452255, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 1.9441719222808833, 3.230484469970671, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.7488166680017612, 2.988257077758122, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 1.5270900465050343, 2.897626249334543, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.2440771954532488, 2.5507671912456797, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.0721593630888029, 2.4491034074121134, 0, 3900, 11, 6, 20, 0]
  - [40, 10, 1.9895081460431032, 3.4157861515082204, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.222871581239357, 3.5775420827011457, 0, 4110, 5, 6, 20, 0]
  - [42, 10, 1.1818670297073042, 2.5841365728587222, 0, 4223, 7, 6, 20, 0]
  - [43, 10, 1.9040041226472417, 3.200515414286066, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 1.5078971815689248, 2.5550652979687523, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.381478986774831, 2.671953225421174, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.39408278859333, 2.6991707937659557, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 1.3459493726298684, 2.773876605671973, 0, 4719, 8, 6, 20, 0]
  - [48, 10, 1.5801364948236298, 2.95457289089814, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 1.2885186412895009, 2.6077602850503294, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.2766172319100684, 2.7248581137170826, 0, 5024, 10, 6, 20, 0]
  - [51, 10, 1.0835822125019603, 2.4467770595311054, 0, 5126, 9, 6, 20, 0]
  - [52, 10, 2.229893251380213, 3.477117320593376, 0, 5207, 9, 6, 20, 0]
  - [53, 10, 2.0632247546372673, 3.629206298756674, 0, 5308, 8, 6, 20.01, 0.01]
  - [54, 10, 2.1742003714266267, 3.710406245791369, 0, 5408, 9, 6, 19.97, 0]
  - [55, 10, 2.3562092549562537, 3.354261839258078, 0, 5511, 6, 6, 20, 0]
  - [56, 10, 1.5402900975028777, 3.0790775248421, 0, 5611, 8, 6, 20, 0]
  - [57, 10, 2.4866008232661394, 3.537933266001564, 0, 5719, 7, 6, 20, 0]
  - [58, 10, 1.7592613712708391, 2.9438664117308577, 0, 5809, 10, 6, 20, 0]
  - [59, 10, 1.8565828627676382, 3.269527202281795, 0, 5919, 5, 6, 20, 0]
  - [60, 10, 1.8879793217052632, 3.256181698362408, 0, 6000, 4, 6, 20, 0]
  - [61, 10, 2.2482682543810157, 3.360746374431551, 0, 6100, 4, 6, 20, 0]
  - [62, 10, 1.8646951845754653, 3.1744858895460366, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 2.5406171397148825, 3.5272912571510027, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 2.2704523589191945, 3.449489114530458, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.6357865908465197, 3.547151938680804, 0, 6500, 14, 6, 20, 0]
  - [66, 10, 2.447033798465907, 3.6446649751012345, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.6115459259686666, 3.8474173527040927, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.169557012654797, 3.752462411610634, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.7631568878731856, 4.114624116868675, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 2.6033878473522547, 3.8885454460155766, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 2.635363919722214, 3.906032768080814, 0, 7100, 10, 6, 20.01, 0.01]
  - [72, 10, 3.035851001741666, 4.054151367520543, 0, 7200, 7, 6, 20, 0.01]
  - [73, 10, 3.1244795736742583, 4.102052923145202, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.5259439205144423, 3.996887566546055, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 1.9321850824589557, 3.332574671625389, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.554707440447997, 3.845060087197841, 0, 7600, 7, 6, 20, 0]
# checksum fnv1a64 250e64d99aac083b
