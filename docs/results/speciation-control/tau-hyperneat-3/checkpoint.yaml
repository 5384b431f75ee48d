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
  target_species: 5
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

rng: 17044775346359155493 9372398613758029118 2906841661159612845 5977300495628556803 4706468032911030851 14524915717038513473 10223835988033305887 226145137826777992 2851869801200517748 9107878187588176683 11992708321374232084 5205062165023534738 13096172090144602330 7746873786535634730 14978218239016483614 10940925916914309698 10163581123312659911 14433681069479045988 3356931810522899638 11231083379187647304 13897656305385685637 2352528949994096176 8605507637488274322 1812654086968118155 1056180373836413225 8365040490696683273 2616857611965737431 2966683458141358749 13910219970060840522 11406794196827163194 4952325548765313114 14521991175804561988 7540856237288659470 170414232679558516 8206505324038662489 2888914997471203309 8879507735281977020 6273390421392096038 812042312299525248 5075374815175042077 5110115868269982138 10892327893909653013 6245964786892347732 11841953262026466383 13350219361404221096 10305394188430283514 17597119855487823284 331815906604512551 16340317667910797466 5871017393628435128 8150902986151237752 18341318525397257737 6555303091103653963 701015927847338852 5355072137881452513 6195136250806167885 9168903091951510818 16537404367303632190 18326114646269719668 3823978387976356785 15820504741737841537 4290910760646861308 17693097600455478116 15050220354750323052 13144725029849169835 975304725347153222 390951321460159648 3895892596943879741 6669941039836862434 7440614362176386662 1489855309512545384 17024922935859480833 7425786047158842397 12972618705925304761 9999509669529592704 14620095335178188522 6254286380592479719 7914402052176699377 9372890212413480031 7511185207602405033 289626666352826446 9248634388967919435 16902776031929820609 13012483548864433568 4797426397932118797 18320588011179903890 11859226639014942674 5023914802611342071 9388751186723481154 12135886380267867453 10232501751044576194 17200574225564027516 2040848787759093515 12850481719612457993 10207620826911156287 3597605738776134429 11595713204199891621 13395964233654054743 1740760521860626615 16856247444971296012 5868656773410015275 9927897522037783552 4715131683007790887 3660264412398532838 14110640459034074772 3287268469523110007 11768785255481062031 9614692402118570085 10402379172020999961 6972779351403716544 12324974755101296778 13295051287155276703 8902205624434268500 10768956051636875173 11190727104509628548 14667178763293883466 1405043988997715846 7664404044064806064 16715249481668695731 6577509372701020494 11151025429164736901 1092727530098168941 14953788798767903800 5295087072038025789 6869756898078227756 4359802911246663879 4946338448453142577 1480251161699182383 5544794726840011684 5226686114441754587 10214121803158381536 712619121704926974 17293635212342748713 11492319946966324614 10443441191722286908 10697116231879218678 12212819847662572170 3625065173711117339 16925130755121067844 11926673273817105888 11881459835462928251 11022434794190910403 603474488106824278 16678235661638786475 6871581065790281825 15946975467660555873 15230876620129600441 6826683727557419625 248265882721135469 1709206789322697803 12591904812739135829 3374307705998769751 15818559804641376453 13725836238682461622 2159119040688072171 11138191763478982637 7319477849507260907 9343988856845829968 2362277783087307026 13842891690744367823 4471081964528305868 16198761633805223588 7771203603025532 16850259653936605976 17283931068306918232 10664379071194633909 7373591348223022471 13737566710215844562 10349440491326992616 7405645942968401487 13668936436450228278 7509987763843456849 6351105327005698352 15064413406934170767 4514395691397573164 4522639155577620654 9564889886538129190 6087000613309487237 16564137034198669714 4440486863982693236 9812775579522386455 11644964718974664569 3400369904561930130 10262148258967397009 6090616582163753800 7776867491576250737 7529231776194081810 15923879835849361209 9700010758579917433 3041568413119196613 11399923776064341717 12537288837390588863 16224983705306707856 11582539027990592342 14927672127359621347 10401194938947853054 2465143826420516038 13394186153759495154 14673747914566610725 10306132306414519021 14460481488881365610 17449647304284636885 12789485131158443253 13290224857798426342 1787409558013260275 6569924313956816085 12612847953985493031 5938965927489398606 2908620334630608617 6688714034619749504 17129649981176172866 10528743375641718077 3655748454099341723 11519553492006720448 10612678930382911064 3822561509633795644 4126914299599158783 5951716562827414030 8431286892016518144 5712007675046880797 2307098036135533562 16474606930597553823 8741643779902201300 16284129031345281137 12887755611247567644 417641878288105495 11313361991220580601 2458010175385460216 5288314947737095836 11315489920323355297 14299354239562643035 6353376519441128929 17374304725861342934 16443432322703357703 14506243525657533046 4000998451871931860 11751235886939146525 17779974599033462700 7958606104391678446 4337416220960408478 649328919807192659 1207905429475397212 7514909163753718690 2843590168744986374 18822451082469585 5072381145098270868 14310656599222712253 3415800356506883637 14052056461896706374 11778490795843482057 15517475897787569613 8023089456261500872 7279340231444633590 3684144996269777218 2896272456540593200 3572411334832725038 148743441480555795 5143068509587466213 16677596423961521293 8500651471433330781 12282819174844706466 13786801245228127211 1835835910704304138 7572393592372747932 2492214015052127999 8957931442973347088 16574827210417163863 2811665445192298859 17606951075443170393 673674128816699470 11399192439447984015 1417746456912879700 12729031679213371999 2883600486725250053 18282832387924359852 12492715712945876841 10829149168393031873 16201415850686920972 15696166365553234886 4319833376481975538 11121139975841730393 7372463365580119826 16469022030983759583 15468658081295375831 15569172860411088582 8753403599677995942 6543987922976280523 5982206116186371534 2543353247042350203 18135393992263692453 15555044893772160645 1129826699724216927 5451345388457020752 208169451467611017 16881917305751858208 5608956592752576558 16021538748870947747 10068700476871306023 1293794800703328979 4378627626312130194 5525227788652320869 12888947787133357981 10165833371026427045 16157264325353360145 2486524724187190996 7508080158230064801 16645249173310934809 4112105900395263693 3362046831153585690 3688699241831038348 2214415816336542916 357210358445239190 202
next_genome_id: 10100
next_species_id: 101
threshold: 8.700000000000001
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 7, 23], [11, 5, 25], [12, 8, 27], [13, 6, 29]]
  splits: [[0, 5, 11], [0, 7, 10], [1, 8, 12], [2, 6, 13], [3, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0100996672253368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4139936713597265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4817490813885623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.424949478295586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4838178166323823, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0100996672253368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925467699718977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.177791476771746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2335137205399116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4817490813885623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8121694946397096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.424949478295586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2631490469635986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11597502432212847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7510340244268057, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6701608720016169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6236029715669965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7082331059484298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6138096567597628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.270162048768229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.979762192732125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2070983566021923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0544728606290108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.672260523691607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.115018198478932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3046873604422176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47097342626309463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20799923652910812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3214775689502679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.473354051274744, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0175714718128568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3728364655561277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20157167945291132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2812191696317745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7196832920280543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.424949478295586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4237206986539598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6724324912456936, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.328861358796588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3245488734511478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4391260416912852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6138096567597628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.629792762648006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5634606325043764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6776286708531325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2512825700920307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39881542318855023, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582759466253582, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.964071092440033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5839425209489383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0019430870226015973, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4441645143087283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.370254881144254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4139936713597265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5689081072946776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5016608784272948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6709735783980925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2470219773254927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22583273461591347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4383553945619694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.381223432218006, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8351288036164874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4838178166323823, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.435576928916539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2529726624817217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2202518597634735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5238570896963521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6963128228118338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3923842568258527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5958058139758277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998058712368644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7854607813099571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43013736966514715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5304795471100474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6814338273999052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8100891477924568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7926365095776606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9496870231052901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23107823279478956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15262415959728037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339418024636639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6737244814780604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2188413344198882, enabled: true}
  - id: 10007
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
      - {innovation: 0, source: 0, target: 5, weight: -0.691323696726987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.127080710330916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47925210679264896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8789312675041114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6138096567597628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44559792704210577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8814256760841694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.95686931869131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5172536540729067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4505884444648505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3046873604422176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03221098158766772, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1751225599287807, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3096243072424507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2202518597634735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.228983231929006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5066979373481388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3923842568258527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20510321522402952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5304795471100474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.424949478295586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6539666011900391, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23107823279478956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15262415959728037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6737244814780604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2188413344198882, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.452044820677628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38529992277528713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.096840845560096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5689081072946776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4125250690285329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0544728606290108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22583273461591347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.789843517498892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20357680544326187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0402832122756105, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.473354051274744, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6247474352771063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4067026396847773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.362518264740077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15936517906012604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2894202180711787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08643585286075495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5238614218406775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19469699609135538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7642395017607678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4838178166323823, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07852674718911008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6236029715669965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2105490047518994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.00034365858925933246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06639572810397554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7915322640037008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22583273461591347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02452909711576079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8116767481094933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.595065607999214, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6789812800361372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36685736177447725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3923842568258527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5958058139758277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998058712368644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4817490813885623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8068203282096724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8100891477924568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7926365095776606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23107823279478956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0754433978443654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339418024636639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4695935014963686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9401045920836326, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21686392096218313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9310239152594617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6247474352771063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6316170513116361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4139936713597265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8240096814721694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4125250690285329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1788555065450932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22583273461591347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2232498369829456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7461278208450612, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5275371250489951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7083198304604821, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4838178166323823, enabled: true}
  - id: 10014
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3096243072424507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9682540959510315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.228983231929006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4278942619550947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3923842568258527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3032497101200104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3998058712368644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7854607813099571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20510321522402952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.952092858304088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9565548140766418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9718653568777753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6539666011900391, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15403315415562618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6339418024636639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6737244814780604, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2188413344198882, enabled: true}
  - id: 10015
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0947325579276488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6725407583228744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4139936713597265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7899220256749113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.95686931869131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22583273461591347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5172536540729067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.424949478295586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14333926267933217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17867530287974132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.473354051274744, enabled: true}
  - id: 10016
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5233503862841562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.228983231929006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7325883867432328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5180706520448597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4817490813885623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.424949478295586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39881542318855023, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.595065607999214, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5081149464756817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3167519603332956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4139936713597265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7271745570939686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4817490813885623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6151326052669741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.714302412441946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45238991672244033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1656394561193978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15235328992006633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06939075145823698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5035555403282146, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43208463043160383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.452044820677628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4981175189102058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.555211338197104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7064545449333584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5689081072946776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5016608784272948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6331830838092187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.95686931869131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3727277826201707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5052803731841466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4542843641453742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5800114862851239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1591539196738085, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6361492751125091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.473354051274744, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.452044820677628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.509190139772826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6236029715669965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.861089943326006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5689081072946776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7396523232304113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0544728606290108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22583273461591347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.789843517498892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2323017667405592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0528452736982077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0526319654735752, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.473354051274744, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13910017806529887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4011967916396775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0146895950258892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.95686931869131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12863899608793444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.104230219276456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12322644907094549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7867458090452378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4838178166323823, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42179062570589354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8144747933952852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6236029715669965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.592055565663972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6005819707613396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1255612858985442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2392141724166681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5937657514323793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23720607885058553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4068156916274615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.145519779426665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5800114862851239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6361492751125091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.473354051274744, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.612595422982662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.20135041773049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6236029715669965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.898748641067395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.95686931869131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.71530907710504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22583273461591347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5172536540729067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.424949478295586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.226949345890612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2971300235635757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.473354051274744, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41835962736222043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8144747933952852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3245488734511478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09407724288086938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473800679609648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1255612858985442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1130853058904229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6815311873905091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.261642311500076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23720607885058553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6865562578949125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5301940294788658, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.605692998738788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4263521404070683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3963615859911622, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.045184711610934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6724324912456936, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5413393418329286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0100996672253368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4139936713597265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4817490813885623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4528843937188554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04320015256140852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.424949478295586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3548472844271866, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4838178166323823, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5161967675515682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8104228130803351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.6283955383258535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6138096567597628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11297611325014711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4817490813885623, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.261642311500076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23720607885058553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6865562578949125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4263521404070683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20799923652910812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4237206986539598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6724324912456936, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0831374374446998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6236029715669965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.051227184082739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.151484112344374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.95686931869131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.789843517498892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441065066403736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0188236529812684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8572804823264083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39201565604944744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6361492751125091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4838178166323823, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0167167030091104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3245488734511478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.149667872111554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.153767154330675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3939326158544456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.025290026223605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6878781822428233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.544286147686662, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4437975028846126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9448086069108537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6779042864539555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3046873604422176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4317490839759835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14167526196477315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.448223957185413, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3409285830886692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.802891614344151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.715771566479025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4849339461400906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8222124830043693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7509282928730692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7283621983867117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1637415519690664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2680067854261174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5568383464519255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7296393457887416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3392524805133332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4901075755042018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.938776162340229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0718275027374509, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8433895942034071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3409285830886692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.802891614344151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.715771566479025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4849339461400906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8222124830043693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.719751510058282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7283621983867117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1637415519690664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020001582303775578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22479596197415203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7296393457887416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3392524805133332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.412406816152229, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.938776162340229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9122527901992927, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3269116335332583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9677248181465495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2767091465293707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4443785072699373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9756042996266583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1545062785792224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0195112818923433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2545242419640552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9013058813167045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1884682497223507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7186297890788871, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8767957372559447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.511582312216951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5723799556988989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.571978929302382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6478963610274626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6309228583454908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.49707341517948755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5045523808732275, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08822313707169349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.957323954045836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4443785072699373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1787336583642065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8787636721930785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3280307971694731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5523649600772242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9013058813167045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.739982580328407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5268410712044238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01983470884317773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35597055015633716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5402478717351666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833591575530938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8402920198863418, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5635593228246292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33828833380470363, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.140540025190912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9677248181465495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2627939473130425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1124289007861767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4301477011666763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4670292672686287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.089855453103682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8222124830043693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0206201957940086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7283621983867117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1637415519690664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8767957372559447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.08439766830131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5723799556988989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9530310961266348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5455434637683255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.026688783834898366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.938776162340229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29209762391569144, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2531757379014291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.957323954045836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4443785072699373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1787336583642065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6302022236848874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15085389245626607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0617625950024767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5867595528482135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3609590858061476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0193567595447257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.899837341480192, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604497505364099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8047598012558121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04371541176027849, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833591575530938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15262415959728037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5962867579430706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.083717831264386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4036281647274813, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073310221592671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6713896066077005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4443785072699373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1295837775407254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.071944528415102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.001704740772588531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3609590858061476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05873663090692083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6651460172599113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2442743699352352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833591575530938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8402920198863418, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1937479991770659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0284217092456465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.219385023811716, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0245302739781121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6243442253166824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7038756873936863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.310874656562294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8965254776728975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2027206236994195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8222124830043693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.688537384456402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11606755315242906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5757378227522992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6922558592971066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6208352595769706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7296393457887416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3159267213580936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7906050042002581, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0888175495915342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9765752428517955, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4076590209625843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0665550403547535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0299727266125145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.091281820772812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7906571759541883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8787636721930785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30037186070824495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7896563880443468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37619550764358695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1202823725796394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31890003051626326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5268410712044238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604497505364099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8047598012558121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6104885443571149, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833591575530938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.741876587002541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7727069192567284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.219385023811716, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7867569785332034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7073310221592671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3409285830886692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1900579489064718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.715771566479025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8787636721930785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5054942925500235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3609590858061476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28687970653515205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6715400844803836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2680067854261174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5568383464519255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8936324835780352, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.65275475004385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3255490573750689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4382789348957896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4471988617435305, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4076590209625843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8161802735884945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0299727266125145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7767685549059227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7906571759541883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8787636721930785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30037186070824495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.516749851755412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5867595528482135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6889980581541622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05873663090692083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5268410712044238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5305040523368332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18908315153294752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4618376125015168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833591575530938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6429432012882881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7727069192567284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.219385023811716, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9254342437201983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.454685868729477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2767091465293707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1604342095546056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4993369205838378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2783521231193866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3280307971694731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.581475351495788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7781197502876958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.739982580328407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2535445915180733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8725265173565864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8047598012558121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5723799556988989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8013585987790585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.051843164117139406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6309228583454908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.49707341517948755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29209762391569144, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9314302364678492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7038756873936863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8787636721930785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0406252981369446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0425021747099261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3609590858061476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13149681593846174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9926834770162791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6441594272185731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9833591575530938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0944370924209141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2601827046050347, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0922802225124344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3409285830886692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4443785072699373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.738667689434488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4849339461400906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35042802237603493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8222124830043693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3609590858061476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1652598475078434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5268410712044238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7472145982327849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5568383464519255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7296393457887416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3392524805133332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48555222886987837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9178046686823915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6263605371582521, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.350803240136361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21345336353412006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9314302364678492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4443785072699373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8965254776728975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6414707947261586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1577022675828887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3493954982687861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.528728095520297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6386048919022425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6208352595769706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8402920198863418, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7096419893619224, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1604104749053823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44402555257955495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3409285830886692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7038756873936863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6776294080507437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4849339461400906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5295105180206763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8222124830043693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.688537384456402, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40405540483903407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5735162199037047, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6712486160822143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6208352595769706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1907685959918466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3392524805133332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0013345138648800936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1676715008617986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3424667672609654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7096419893619224, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9677248181465495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0627518342817415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4443785072699373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4993369205838378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7439865039477676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3280307971694731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5523649600772242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3609590858061476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05873663090692083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7594389302566906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.836279168010438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.198391988359782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5723799556988989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3480583088267147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8402920198863418, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3018197954981938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29209762391569144, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5972597022650568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.032544348022741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.150539431971243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.610039151075782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4489963081066578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4249135667027197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0467392822696833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7283621983867117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7217441842257896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2680067854261174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0149026505852534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3392524805133332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4901075755042018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8190423269010937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8133176706419651, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9104899375129157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3409285830886692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.032544348022741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.150539431971243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.673018748119465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9510337050835682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4249135667027197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0467392822696833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7283621983867117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7217441842257896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8265788538061485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0149026505852534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.807670984107117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4901075755042018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7717232695780243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9790500622273411, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8133176706419651, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4832637407535826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5972597022650568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.032544348022741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.150539431971243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.610039151075782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1481069790310659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4249135667027197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0467392822696833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7283621983867117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7217441842257896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2680067854261174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4824500016253286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3392524805133332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6685335111031847, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5752036644698176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8190423269010937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9986322983603996, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6329819409119777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4531497771182793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3409285830886692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0558900524826975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2004330099442773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.673018748119465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1698173712521025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8222124830043693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7595092966486804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.739982580328407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43304659355898373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6351671610675858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35597055015633716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5723799556988989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21272946471627313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7395147820711487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6309228583454908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.193041604193804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8133176706419651, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6329819409119777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9677248181465495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3409285830886692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.508982075272198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34570047104241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.167208840257807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9035721828174759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23787798731486057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3579294958328032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1675030531697967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3824697952348404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.922885110988834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8767957372559447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35597055015633716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5723799556988989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7577691507500186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.384018674718107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6309228583454908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.938776162340229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2705741895655275, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3368914791146311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11023295589063176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.032544348022741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.150539431971243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.610039151075782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4489963081066578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7633334741605793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1234306405544374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0467392822696833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7283621983867117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7217441842257896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6959367299271655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6733232922896695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3392524805133332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5003543321436943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8190423269010937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8133176706419651, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5972597022650568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7216269533719519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9150579493352881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.610039151075782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4489963081066578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5901466189488003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4249135667027197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.281597439543275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7283621983867117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7217441842257896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2680067854261174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0149026505852534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3392524805133332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4901075755042018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8190423269010937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39985332089398545, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0157786720869115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0509048085093253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.032544348022741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18556487247967368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5341431946756727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4631473879497838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.140183936658716, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09307198374750889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.079529754053738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6934693602439534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.034839438472543005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5825771617583054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.114306789092308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0509048085093253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4300248374476716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.019856999341932607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5341431946756727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4631473879497838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971082176229447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13026044257925518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1478590671368505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09307198374750889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.079529754053738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1874649869356237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.938776162340229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.592551372357018, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0157786720869115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0509048085093253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.032544348022741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18556487247967368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5341431946756727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4631473879497838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9321396127163943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9712967795754353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14939737901180483, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.28692168536531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09307198374750889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09548791416573588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07438025833689554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24734713045073187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0157786720869115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0509048085093253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.032544348022741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18556487247967368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1559260868125527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4631473879497838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9293278208319058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.156743300256413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08607283434135526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.551854783284635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09307198374750889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5465751797120022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.577728115046273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.938776162340229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.059093529379718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10993133960017742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.242435266474096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7659310575444676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45021315611842305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8661419153449845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7512734791007156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9302849050452853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2931802101167742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8794129466606867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5001109615451488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5677579630506928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4990429952482227, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8418329437398406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.059093529379718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.141328116826003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8789400409727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18286052115294862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7420687806230302, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4029234103840987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3926712031359423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10993133960017742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3106263234906897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2334786674247376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.280193347032211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1684920439223319, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.129919565740204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49574419252130536, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10993133960017742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3166537721893197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6307301926430406, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1540117649115256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21817833109499912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32254611673969186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10993133960017742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.007107185481448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.983326926126562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3909313800458699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8459362538083361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15820453268386414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22015475811773166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.70915690285103, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.059093529379718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14818142932646905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.339027226987155, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36403433924698664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.059093529379718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.020613571295799993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6420454498924254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10993133960017742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6626176727276736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8403690679873317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08474521653836198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2101914951564146, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2939548865185632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8626708001426586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5697548347232586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6626176727276736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0483860343796274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17243539013785178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6715853394718393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18808386184563064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8417630991003249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30448291583031173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0362529280127517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2381791341487394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9252756857242463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4390828197976323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3478273157256939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.910765665819799, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35463142093718103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23160185389365404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.676084074419599, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.628362835017442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.883786915557667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5389625950985311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23401586665569823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03152772086651563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22109087206519068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.150779647711217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3835500825192573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42943916155476647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5956433594853994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09800039892772232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3915247573397721, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8624990276662556, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3575269206620133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31336593218499414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46458018257278205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.028755848216935637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7096981858577451, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08907893392224342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05737557657369216, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.475398765861747, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4332825026636236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3038543786945245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2461117213316122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31860979920404503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5423301472156247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2353745185812233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20724945136684342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.794797996573299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40440120462097784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10338971832476801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5069034563238115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.434464822273619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4464145249112692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4192774344633007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07898335572328286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.091287896756585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.271951935061321, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2917893927143056, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8794233731232755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.565159074494421, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5175273534915087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7115221732590761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18808386184563064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2566066435904717, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2118391460931546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9069971309917761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1613174451795421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34991438878759407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.037499068984602785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6105152307460184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9775210772509608, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.658371994560703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0289639710844964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10976835334197026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.87243726510087, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7118932574581258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5595382793605506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31551749235283677, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47037380419962804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6626176727276736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6546760925543857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2617656446591894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6378753475633174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18808386184563064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1262876596673124, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04422673754027148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16358275785162157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3218584504428192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16518858102142703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07517037001509286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18384849689179006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.731551006610398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1101815653960391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47684045054222346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5217448418017465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5499619860790204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5792943684515695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09986535289266915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.475566499933346, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9938722920858707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1269600002938811, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35393296849258365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3105263217078906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11605617935853507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6568263708449236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1716969889189017, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48112413074887883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3331777095734036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6626176727276736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6034589173043698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3631953219280177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6034589173043698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14633413287490632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2355546667780215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3064715537909068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24647768543388726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.27913816902256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.359772243563164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07235488773588483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17580312677209586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3176557138834001, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1905339272013611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7412629080386788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4344877686794866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2728478705896675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47907065710831964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.059093529379718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17093836937172358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7176080324694791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9195516711177838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2735053821724317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4729481789241554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.068365906873532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9344643133228725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1716946164893611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1994092249897266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10594522046638569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9366282163838044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10993133960017742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.777514844697459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6034589173043698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2167473529180819, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6797220758124196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.705900617546394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6942933682738548, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6809979319667051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4204985590119037, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4509183062919642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333746048958055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3928703123422457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6034589173043698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.937824723241159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.059093529379718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6034589173043698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3539570343512432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4078224763532987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6803186827757978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0024608178276435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4051528866051027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9212071670790657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3758665282941538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49482516281458083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09198888271877259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48292129000173156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7937723269628385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18808386184563064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6369506101871278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8259905664066916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6626176727276736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23325969003035882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.414122465834054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6626176727276736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6034589173043698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48564914602515274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0393178183112335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3304734156749729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4426135824520834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10151133349933121, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7347364256921254, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6626176727276736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5214490103682972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1457884272964723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8460899556720372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2505648627250983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15803269234856132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38707361057923984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9123651129893122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1177068114265925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2726495962438336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6626176727276736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6034589173043698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24284663710610233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1615515002396593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.010452139366555757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.402379599776129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8311969974630018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5665355825529628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16400150777737932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12899291947715041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3114328801059029, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9420725126047942, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18808386184563064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.46141558901828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24221905158173007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33118673035753066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1972075819361927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9125414093414905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6964672660629013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4963202256636834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4809319787419375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6989025031226458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.059093529379718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.322321085660514, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.158823748177388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2667544271198809, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7324872546303538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20453349352503758, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6875641806948732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.815349497654356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508747163529476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3629312529578264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.004839309593441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8439834311818062, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4835410467704966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04682608723770909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6981804054850256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.268746850724145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4222034145946532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07078224540533673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22920177258243624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44463272069388304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071839175763226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.214530108827479, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7011791994472336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1921103162644138, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20995279287225843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1213041956293763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6549692419840845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.638826669783898, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4182438178382346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8176064728605383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.564379577506532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3481366573534521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8640641020558154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0801727137697505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41874525921044686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5938059292104627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7115797558143371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14891751961538247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18808386184563064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
species:
  - id: 68
    best_fitness: 10
    last_improved: 62
    created: 61
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10035, 10044]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.08255156025775143, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.452044820677628, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8366152354536947, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3484835535291257, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9675625134531918, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.5104656719357634, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8521867632802649, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9530626218377104, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.46541913591344763, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4817490813885623, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.191853909549472, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7515408584766652, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.6506000109731196, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.261503218019001, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.13880587137744893, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.023262084113366166, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8623854352685747, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9710821755932891, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.35422482223440444, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.473354051274744, enabled: true}
  - id: 87
    best_fitness: 10
    last_improved: 89
    created: 88
    members: [10028, 10029, 10030, 10032, 10033, 10034, 10036, 10038, 10039, 10040, 10043, 10045, 10046, 10047, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4076590209625843, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8161802735884945, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0299727266125145, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1604342095546056, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7906571759541883, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.2783521231193866, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.30037186070824495, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16209425139957317, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5867595528482135, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7781197502876958, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0193567595447257, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.899837341480192, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9604497505364099, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8047598012558121, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6104885443571149, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8013585987790585, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.15262415959728037, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5962867579430706, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7727069192567284, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.3351676016131937, enabled: true}
  - id: 88
    best_fitness: 10
    last_improved: 95
    created: 89
    members: [10041, 10042, 10048, 10049]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.481111211678846, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2565951933279702, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9314302364678492, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9909530244024412, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6501349811647668, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.610039151075782, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.13931493102755, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8222124830043693, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.008236357836059582, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.40405540483903407, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9926834770162791, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2680067854261174, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7296393457887416, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5492162349180326, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.06741445035243243, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2633845126965877, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.938776162340229, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.398211183656364, enabled: true}
  - id: 92
    best_fitness: 8.34680791514041
    last_improved: 97
    created: 93
    members: [10006, 10037]
    representative:
      id: 9961
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0157786720869115, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2024463342907226, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0509048085093253, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.032544348022741, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.18556487247967368, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.5341431946756727, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9685184722702891, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4631473879497838, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.140183936658716, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2458980753168672, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1875395829343758, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.09307198374750889, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.079529754053738, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.07438025833689554, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4106236993962926, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.938776162340229, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 99
    best_fitness: 9.96962696087661
    last_improved: 99
    created: 99
    members: [10088]
    representative:
      id: 9986
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6621323491434035, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7889142264939129, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8087148345188009, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7934803659587646, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.77865495709282, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.673018748119465, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1135229212309557, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1908838089322602, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9013058813167045, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.18752556742653603, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.21113122967680326, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2825483266839766, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.12841327396845859, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.04310073288688955, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.36130005316946046, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23540670581069284, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.18808386184563064, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7313628491575823, enabled: true}
  - id: 100
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10031]
    representative:
      id: 10031
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.1927773420324206, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.08822313707169349, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.957323954045836, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4443785072699373, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1787336583642065, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8787636721930785, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3280307971694731, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0068976804120908, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5523649600772242, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9013058813167045, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.739982580328407, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5268410712044238, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.01983470884317773, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.35597055015633716, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5402478717351666, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9833591575530938, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8402920198863418, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6475379120906839, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5635593228246292, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.33828833380470363, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1182
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3389444170421001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1985895162070035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10894556950301482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.833264016716809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.021663191644849755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2730717820249082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03914885553501346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6339392264977814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2762683262462884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8390260808875893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5303626381910922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18168516826042636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8136313189240311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41871620296070056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7299309785773529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03882628131475663, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6248696334218703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.017908450714644253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7147671379510312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7294838732593486, enabled: true}
history:
  - [0, 0.5607016335209278, 0.005669255096906408, 0.055786275590542944, 0, 34, 2, 5.7, 20, 0]
  - [1, 1.9865791598636642, 0.06195352002300856, 0.29923003859326647, 0, 130, 5, 5.7, 20, 0]
  - [2, 6.004489784666506, 0.11217838014098175, 0.6633365052193827, 0, 201, 7, 6, 20, 0]
  - [3, 8.375803246125079, 0.36627744440062565, 1.5089495185032726, 0, 319, 3, 5.7, 20, 0]
  - [4, 8.907236519804155, 1.2502529815063208, 2.4001709970889404, 0, 473, 5, 5.7, 20, 0]
  - [5, 8.907236519804155, 1.3743724252476845, 2.281817316528096, 0, 510, 3, 5.4, 20, 0]
  - [6, 8.907236519804155, 1.0596738271272013, 1.8801982871157572, 0, 600, 2, 5.1000000000000005, 20, 0]
  - [7, 8.907236519804155, 1.2236965244348768, 2.1196624797078556, 0, 754, 5, 5.1000000000000005, 20, 0]
  - [8, 8.907236519804155, 1.0871688785338676, 2.088055878460824, 0, 800, 6, 5.4, 20.01, 0.01]
  - [9, 8.907236519804155, 1.1028506322564464, 2.2603484912786858, 0, 900, 5, 5.4, 20.01, 0.01]
  - [10, 9.537357507144613, 0.9578337678504163, 2.1622920704028776, 0, 1028, 9, 5.7, 19.98, 0.01]
  - [11, 10, 1.5262251035984746, 2.617172602327579, 0, 1182, 6, 6, 19.94, 0]
  - [12, 10, 1.631387469910715, 2.7203034684227463, 0, 1246, 6, 6.3, 19.94, 0.01]
  - [13, 10, 1.2303941160325338, 2.441845975266675, 0, 1336, 7, 6.6, 19.85, 0]
  - [14, 10, 1.918549134648526, 2.9219767655305793, 0, 1400, 4, 6.3, 19.88, 0]
  - [15, 10, 1.4122047182215518, 2.4043484544362492, 0, 1500, 6, 6.6, 19.79, 0]
  - [16, 10, 1.6143008824787142, 2.645742110273871, 0, 1606, 7, 6.8999999999999995, 19.88, 0]
  - [17, 10, 1.538258188347381, 2.670561201200027, 0, 1709, 6, 7.199999999999999, 19.82, 0]
  - [18, 10, 1.8992941527238703, 2.9282213600812095, 0, 1818, 6, 7.499999999999999, 19.71, 0]
  - [19, 10, 2.0066339753147546, 2.955541197465063, 0, 1900, 5, 7.499999999999999, 19.58, 0]
  - [20, 10, 1.3338761677271576, 2.4765674082292866, 0, 2000, 7, 7.799999999999999, 19.8, 0]
  - [21, 10, 1.6279796744990693, 2.828360104014034, 0, 2132, 5, 7.799999999999999, 19.94, 0]
  - [22, 10, 1.7158127906738279, 2.975668828444464, 0, 2200, 5, 7.799999999999999, 19.89, 0]
  - [23, 10, 1.8379725922040577, 2.812972111340936, 0, 2300, 6, 8.1, 19.97, 0]
  - [24, 10, 1.516981946843228, 2.579329782275554, 0, 2400, 5, 8.1, 19.78, 0]
  - [25, 10, 1.4261774692970501, 2.4480622960410736, 0, 2500, 5, 8.1, 19.83, 0]
  - [26, 10, 1.9685349500933556, 3.0347927587463532, 0, 2600, 6, 8.4, 19.61, 0]
  - [27, 10, 2.02812131307014, 3.047476857649306, 0, 2700, 4, 8.1, 19.7, 0]
  - [28, 10, 1.0857119773158457, 2.2207283687282535, 0, 2800, 5, 8.1, 20, 0]
  - [29, 10, 1.593134279581178, 2.883353604571705, 0, 2900, 2, 7.8, 20, 0]
  - [30, 10, 1.3116123564445754, 2.3630460485437887, 0, 3000, 4, 7.5, 20, 0]
  - [31, 10, 1.4402676221220685, 2.5496983004355083, 0, 3100, 3, 7.2, 20, 0]
  - [32, 10, 1.2733292140951604, 2.2777253907711787, 0, 3200, 6, 7.5, 20, 0]
  - [33, 10, 1.2446137120968552, 2.3876972096455895, 0, 3300, 5, 7.5, 20, 0]
  - [34, 10, 1.0355857923052563, 2.3040176082434267, 0, 3400, 4, 7.2, 20, 0]
  - [35, 10, 0.9493931281182811, 2.02615931574191, 0, 3500, 1, 6.9, 20.01, 0.01]
  - [36, 10, 1.1038247884978118, 2.3939443517712196, 0, 3600, 2, 6.6000000000000005, 20, 0.02]
  - [37, 10, 1.30819774807063, 2.259233630094146, 0, 3700, 4, 6.300000000000001, 20, 0]
  - [38, 10, 1.495182592415855, 2.4612036497572314, 0, 3800, 4, 6.000000000000001, 20, 0]
  - [39, 10, 1.7808948868169348, 2.6075741993228188, 0, 3900, 6, 6.300000000000001, 20, 0]
  - [40, 10, 1.4997867831851444, 2.2459298035117303, 0, 4000, 6, 6.6000000000000005, 20, 0]
  - [41, 10, 1.9375093196683457, 2.7581733060593616, 0, 4100, 5, 6.6000000000000005, 20, 0]
  - [42, 10, 1.7504657247055955, 2.738712772828183, 0, 4200, 6, 6.9, 20, 0]
  - [43, 10, 3.0263557306107542, 3.1501022587766525, 0, 4336, 5, 6.9, 20, 0]
  - [44, 10, 2.524360258687308, 3.071228188646374, 0, 4400, 4, 6.6000000000000005, 20, 0]
  - [45, 10, 1.8073093350338656, 2.8608801723222768, 0, 4500, 3, 6.300000000000001, 20, 0]
  - [46, 10, 1.7282646017504888, 2.765360420125871, 0, 4600, 3, 6.000000000000001, 20, 0]
  - [47, 10, 2.2943314156314507, 3.0616832285345286, 0, 4700, 5, 6.000000000000001, 20, 0]
  - [48, 10, 1.9266358299470168, 2.6844415833205866, 0, 4800, 6, 6.300000000000001, 20, 0]
  - [49, 10, 2.440046101737367, 2.8837468010373635, 0, 4900, 7, 6.6000000000000005, 20, 0]
  - [50, 10, 2.314962102281119, 2.9853966603457205, 0, 5000, 6, 6.9, 20, 0]
  - [51, 10, 2.689310847873839, 3.3467033667821826, 0, 5100, 6, 7.2, 20, 0]
  - [52, 10, 2.237856640810886, 2.8292287044932665, 0, 5200, 7, 7.5, 20, 0]
  - [53, 10, 2.3214157462311213, 2.9479263468261245, 0, 5300, 7, 7.8, 20, 0]
  - [54, 10, 2.245882199199449, 3.1376539015157143, 0, 5400, 6, 8.1, 20, 0]
  - [55, 10, 2.226237691989515, 2.787574910813259, 0, 5500, 6, 8.4, 20, 0]
  - [56, 10, 1.7516354714966125, 2.671537240891263, 0, 5600, 5, 8.4, 20.01, 0.01]
  - [57, 10, 1.7617319362275778, 2.765614146190053, 0, 5700, 5, 8.4, 20.05, 0.05]
  - [58, 10, 2.483394043267155, 3.0218658567329313, 0, 5800, 5, 8.4, 20, 0]
  - [59, 10, 1.840746167183164, 2.80507430414912, 0, 5900, 4, 8.1, 20, 0]
  - [60, 10, 2.8588701200854683, 3.144843068417235, 0, 6000, 4, 7.8, 20, 0]
  - [61, 10, 1.692334864196211, 2.676195248076142, 0, 6100, 4, 7.5, 20, 0]
  - [62, 10, 2.359517063914919, 3.112742658756871, 0, 6200, 3, 7.2, 20, 0]
  - [63, 10, 1.8673008040086787, 2.7776268187380753, 0, 6300, 5, 7.2, 20, 0]
  - [64, 10, 1.857605586135835, 3.0440792320478978, 0, 6400, 5, 7.2, 20, 0]
  - [65, 10, 1.8403766515868214, 2.76806654546189, 0, 6500, 8, 7.5, 20, 0]
  - [66, 10, 2.151968879159791, 2.853835716268434, 0, 6607, 7, 7.8, 20, 0]
  - [67, 10, 1.9611966057534373, 2.6841505806027066, 0, 6713, 7, 8.1, 20, 0]
  - [68, 10, 1.7626292546077966, 2.535150397574973, 0, 6820, 5, 8.1, 20, 0]
  - [69, 10, 1.947402467894749, 2.8021401442124243, 0, 6991, 4, 7.8, 20, 0]
  - [70, 10, 2.4808659155003467, 3.189886319711585, 0, 7019, 5, 7.8, 20, 0]
  - [71, 10, 2.462367353533784, 3.0537490625024066, 0, 7100, 4, 7.5, 20, 0]
  - [72, 10, 3.1569512580811705, 3.4672627355318424, 0, 7219, 4, 7.2, 20, 0]
  - [73, 10, 2.8846203104532564, 3.3346743125152494, 0, 7318, 5, 7.2, 20, 0]
  - [74, 10, 2.6333801404773562, 3.281324053713608, 0, 7411, 6, 7.5, 20, 0]
  - [75, 10, 2.1922488041069057, 2.880582564318096, 0, 7500, 5, 7.5, 20, 0]
  - [76, 10, 1.646650613263196, 2.7596668731179053, 0, 7600, 5, 7.5, 20, 0]
  - [77, 10, 1.7841975399791832, 2.7972387958350384, 0, 7700, 8, 7.8, 20, 0]
  - [78, 10, 2.145418766650424, 2.9375845441946558, 0, 7800, 7, 8.1, 20, 0]
  - [79, 10, 1.798876056605084, 3.0976055011308907, 0, 7900, 7, 8.4, 20, 0]
  - [80, 10, 2.20111736243489, 3.260153041161873, 0, 8000, 6, 8.700000000000001, 20, 0]
  - [81, 10, 2.5147923096133487, 3.234313708557336, 0, 8100, 6, 9.000000000000002, 20, 0]
  - [82, 10, 1.7977743093754277, 2.853371413998986, 0, 8200, 6, 9.300000000000002, 20, 0]
  - [83, 10, 1.9519810237940651, 2.9778958694393776, 0, 8300, 5, 9.300000000000002, 20, 0]
  - [84, 10, 1.8747204688143828, 2.887523621586111, 0, 8400, 3, 9.000000000000002, 20, 0]
  - [85, 10, 1.8429930880178864, 2.743918066245529, 0, 8500, 2, 8.700000000000001, 20, 0]
  - [86, 10, 1.165301673598823, 2.489209732714565, 0, 8600, 3, 8.4, 20, 0]
  - [87, 10, 1.5024143781396353, 2.845573179821881, 0, 8700, 2, 8.1, 20, 0]
  - [88, 10, 1.4272018339943535, 2.6079355652584173, 0, 8800, 2, 7.8, 20, 0]
  - [89, 10, 1.7049521571884936, 2.5708985618443068, 0, 8900, 3, 7.5, 20, 0]
  - [90, 10, 1.4521797811726174, 2.538537796394664, 0, 9000, 4, 7.2, 20, 0]
  - [91, 10, 1.7737475731276178, 2.6836772980431918, 0, 9100, 5, 7.2, 20, 0]
  - [92, 10, 1.6842419292766118, 2.706491561975894, 0, 9200, 4, 6.9, 20, 0]
  - [93, 10, 1.4868934635902138, 2.603820747342101, 0, 9300, 7, 7.2, 20, 0]
  - [94, 10, 1.4636706995578663, 2.3153800937211146, 0, 9400, 6, 7.5, 20, 0]
  - [95, 10, 1.6516914553097926, 2.4806439390222637, 0, 9500, 6, 7.8, 20, 0]
  - [96, 10, 1.5437513372940617, 2.4728023446883043, 0, 9600, 5, 7.8, 20, 0]
  - [97, 10, 1.600858737316097, 2.612727027349808, 0, 9700, 7, 8.1, 20, 0]
  - [98, 10, 1.4155231843642258, 2.6820578967667608, 0, 9800, 5, 8.1, 20, 0]
  - [99, 10, 2.0175519418844137, 3.212217453846336, 0, 9900, 6, 8.4, 20, 0]
# checksum 3e4ac54ca3a81146
