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

rng: 5821556251603128971 11894731789531137807 10846078029135697686 3273171836158941882 3962767756475992562 12833846918397658773 1516687306034511767 15155569833175322350 7932144141316953948 4751391498646947940 6182269649035130471 6385520871916592829 3551115713108993780 11489352580091013675 1923970841043709474 8644919234906501194 9376047733109847236 8975544615939314890 6042688266499098043 9842372431002656334 9571226316805472866 12902184872868059251 8672429223262865889 15450073540855827149 2086608089698165207 6368136311956765666 1171555618288753632 16075373473024311315 4257408355342245366 14838195009550643148 4531278080886757272 9796976609215857163 11873292585194855876 3587310646132044814 13359071270361818025 5918083538102037738 15001582599543726899 2739344359002374303 2986342503711715384 5419861661590244601 9919313211952843272 7895768428534997279 1672084513654885612 5836528635998135229 12992097881367731855 1639199465875271519 17935329591078947614 8598714591201744921 18348428363551765350 5217412768239543876 3154762230093687340 2326425568365341019 12625609123705770017 7404177705435701625 13052099999072495685 4545436952178716005 2076178570420292110 3113893460829799108 9157799107668137390 8064752554003207656 12409295007390899212 11936943371528206655 10880496826760905087 7589329681139908794 18128151089727909059 13809524055750669695 14442740767730409777 10156262711134826244 13960509164131033429 12438283859527277323 7248709139337528381 8697017810283668095 8992217723880967726 4774097036433669300 14032460681465101090 11061093471947002388 4089040192559625288 18345009603120312780 631982747575747877 9289794149660062828 5987021106248833172 11973041920847295823 5926009955140571685 18292063467655969535 2362387176780253585 7477495940784041845 13049031308104791343 11124708427392410222 16769918096803417031 5504501914867864727 5126422018032856648 6981160759570503447 4592538940429288709 17773386323140144706 9563776263075112355 6711431568129380325 5252093077475525122 6489493528171970121 11648492223182893310 6881932902536457642 11405090827538330995 4083969952041785114 8356515106583615644 16871416985263224427 16245489749830893328 693991255090395088 1906463227047714678 10225559354515645990 6795057406336255453 12189549745124880398 8937192856343534801 11385735762616846867 2253793624589010129 9249647718457822506 18341877593860704685 13321980624351157854 8658327041848562957 11413810479195053999 15793029759192031546 12946916126401498508 16859249709838185170 3975663349520958148 8546371455465055605 7540532599689372837 14527117026960481461 16117801324133243258 11960975690727478260 11385020598203018378 12576989167111155720 18173556330053251016 3765769751128784531 3685943258408139354 6213394628086308389 13725751846462002864 12307196631962992670 5940791671628631976 3583839025495356592 1997265943366703416 16075030124759941066 7226728449263617561 9357761373750404929 1050871800884193452 10477834192536178985 2137873223301905794 10523735030045582208 9768337199903795477 15764357780082467425 12916205492672364607 17228846620313507942 6572884596749809872 6534034903911413005 7356576572623641401 7067924230925777422 10417129267803400983 6837967790531967591 11662177432679866162 1579909921495981078 9491534992832506530 8272016700384964552 10246150505541017631 682847092937597870 7053519016138635318 7298135472625773730 16708091909633427210 2558682848238904536 34377110899352468 15506213950871799492 17895778905921785829 13702953881689607059 15975113021532045768 4811777232655771969 4567779296796927812 2706437144670103998 7304373425828500604 14732082675502313740 5561361829382456854 18325412240485943471 14092670131997553900 5074486597210692421 2612261376062000152 6614891959684630076 13243352942811661731 6346992444737981524 12205156943332580699 15945580709503082471 11196668490874938803 4635069370481957035 7303073626083559810 10823688765401297029 5229104311386514450 5041803550550596641 7505793645836379168 4761011125232077968 12864937919867163185 3930324384968903630 3317731520316759987 3213795451559850954 6527117325313617234 11351016508021511661 1999449433754379250 15758219900872230189 18376234126362668184 6137153004952066443 6799583412783312369 13688747069124264672 7541454241248589319 1776585221509896538 9022549518091519009 12705408942974290253 18391605968836119738 7668580503016304621 1646937153682593247 18149550922370810579 7423442521934721763 9907622030571397213 9006048159535459028 6300943572671609923 13311504972481882708 15421408320054432316 7212081548780370669 13891793277637961429 275839275970962852 5858752584141093831 16535594182795334062 5214947680221526119 11369478121283969788 8878594337052618696 17020726255575522811 16747484568192252259 17909087922145262752 9371764154219715774 1843570229091448287 1946782607538293414 5080492499472698471 12496211820354508514 13126772993337548973 4218820844791174696 9870308753256612151 4926143290734974344 10000663502032310756 13155107917939557793 6584599303111072436 18152092139847526486 4151745584263621698 16761337497923656133 15115450857844361389 5741835503829092991 8231834730724234303 2980522020999937887 12804827324398187873 7030342749818440916 9324404285974649754 1534327361339518170 342301573431930643 2634642851191114378 16846093210388037089 5755876887775436272 17156234035294497873 17313250586524036171 4425020600649802181 6290274862768220492 16110974717010190836 3583356610926509361 6889682788801102274 2021537840482130985 4400180168069317937 5455437697705785587 7079558470570675641 9851326331943573135 8280092774782923758 15730098549468854454 2573470152981837533 12658168628933092948 9624920752717961015 13261657809105942764 11020865156395331168 5750835169675083288 8868774283358940511 12833493113840938919 12363354864199656126 3498405856957808256 10182163755121810107 12852518613889351193 3521907667126597838 9554015971681602821 1498837303235807748 3101916669873936298 7060321937364380468 10785108367646020254 224581869854110858 6752261754394111898 17628157974841226957 11132433046569580591 8821255577509479116 6413015975272667490 7883847095646998376 15317399335861056959 3079775032662895076 6412353037139252272 2144157148490233404 1892930495147320220 12549892608266482213 8288901271031671389 10982049348681786631 18270879211569872291 12186080990892203126 10775312799633404829 5872823510894839029 14620688603924170348 2826117401473276372 18211784058019399117 7748585593821654942 126
next_genome_id: 10100
next_species_id: 17
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 11, 18], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 9, 14], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 13, 22], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19], [12, 6, 21], [13, 5, 23]]
  splits: [[0, 6, 11], [1, 5, 10], [1, 6, 7], [2, 6, 8], [3, 5, 9], [3, 6, 12], [4, 5, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07854079502288977, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7275844241054004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3755104853396014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4246084648598412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1655487043368764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2796916449860787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7637494661006118, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7849832694098593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36301289957102856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.688358178533984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6123213228992241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8599688948994548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3230130913125397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3632427226867785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7428645138822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.882929970337543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9788699600059046, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4760375204083753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31736460495933494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6776555516435084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4549655395187593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5543703872992782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6704829984438938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9083038997721022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.266061570781466, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5765274049059346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33776670698172495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.235929791229489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1270357066912187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2000464267852244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5086298004708376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27787530684221395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6027399947265057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6563021683537014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33193185488215116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.214971846779933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8258090843434052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3125366566343174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6338715122638297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3429552665857538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7910312583063996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.110578478517365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9370344291453122, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.463202525523961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.258057389811593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7383457870283936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5315683240021589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5081340705421773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.553677709173697, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3627104494113595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6829053169496015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6555421864824995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5651139574884443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4552732709242486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4159384094538354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5565647681505617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38318215548140805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.321947859461585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8378590656275313, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1420517653976772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5421992276312393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40600556753797207, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3627104494113595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5961743479487045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.545295813514878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6611397825444445, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9635480610767893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.185048687841958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.162466909925539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.514044707916953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3125366566343174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6338715122638297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7328920522449532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0868605082722946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1255742181108097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3346889648352904, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7880312384526165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0817662675851896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16839097081092036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6453501170966498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3620735569777593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.048931184332565936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6040080048701588, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1300918136143165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2245344538162724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8963164738557972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.840268554010514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.054188195632558944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7695211645545115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22942356782859402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2308970861130177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5565647681505617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.267123163992087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6776555516435084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7696950505465456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34620024452133086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7428923896916735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47595440039579434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2058378388178736, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.358065336453157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2245344538162724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8963164738557972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1490061198376198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9276763063090665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5081340705421773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2245344538162724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4455389378822945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5031990517075966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.840268554010514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9276763063090665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7153381570574466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3397737300879311, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4159384094538354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33776670698172495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5827748304753242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.764160442706413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.867882317117075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.044102579148929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5765274049059346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4243144415923473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5765274049059346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5565647681505617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4246084648598412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4306968254735856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2476000171139408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9357960325759311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.443965692362934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1171979107803456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0697991801676134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1655487043368764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0551575631444878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35320768245795775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7472712988435006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.372044221688458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9482435360980674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5765274049059346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7448524081140402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6889539618705872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4246084648598412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3429552665857538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9809330121802198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9740429476477979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1300918136143165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2607657095607532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5743380483383776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7383457870283936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9083038997721022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36143706729393316, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2306337204431808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.679335444329783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.049475782113413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7332561154418065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9044185487347436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0940494092633668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0118967878924237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7383457870283936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1735695904259924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.553677709173697, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1300918136143165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31905276680469696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1714446452687541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4549655395187593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3429552665857538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4638424261398465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2245344538162724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07289614121525911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.840268554010514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.605961510171266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7153381570574466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5421992276312393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8333466285839877, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5565647681505617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3125366566343174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9411407653432503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0868605082722946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33193185488215116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5565647681505617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1546465599514374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2014242071572405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7389102357201138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2745837156096362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33193185488215116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8128999341351977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1696557293496417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6193370182482028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5081340705421773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.553677709173697, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33729649066854406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08773800537226176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8479176075060448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.995592107613687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07854079502288977, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4557818039634819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8963164738557972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21621619031044914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.840268554010514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.440269704493639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1451131434746904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4550463894728801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37921704234662923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.044102579148929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1677786408891022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8479176075060448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07854079502288977, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04814899677150675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4211338252679235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6123213228992241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7262385826328126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5565647681505617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3947714851277464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2007810143762871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1051526726388925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.392587348125323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5439085857560214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5765274049059346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04847135171235917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9084829766396565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06110093071135453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2717192453488266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5056321115655709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360756384457639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7637494661006118, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4246084648598412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7943373141163739, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1270357066912187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.504862415315403, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5565647681505617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06541530236204346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8825347739436956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.453687089315258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07662768361173983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.581908118727914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0301481960446526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6776555516435084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4041193545772823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07902198010155012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1156021925289152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9347028318398354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5543703872992782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0868605082722946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.197590763472542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.953057235132782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3959500919279897, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7880312384526165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.79304128202322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4729030078614081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4453610861060047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6070183860405671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9997878621072749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42848968267492943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3619958993829393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172862047412124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5471630417834333, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3627104494113595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13100093395003776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5961743479487045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6357117238735897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5519325066138558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38223107343779694, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8226757622277827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.885067067006075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.695448146719602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3065371673232419, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5731327550203991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5269868569704874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0178727398190786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6322491993044919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5421992276312393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2306337204431808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0012794311993919172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9463613826043962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.887769850955665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.98533984421669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2245344538162724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4391739086717416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.149604067741133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7383457870283936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5081340705421773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6776555516435084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.460058554016928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.51033437281796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07902198010155012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3627104494113595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9994867262403081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5022952987887405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4325333789261028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4120930724819707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15319621565704256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.927121025013365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7929913709693541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8853434587563274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1655487043368764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5421992276312393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9542635974514821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0817662675851896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30512845763723023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9381120767458246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9003321831675384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.817085282009102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5559556925619542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4549655395187593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4652132328275433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0890694514967776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.302223454454802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3627104494113595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6776555516435084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04093073011338211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.747229114595942, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8902201300129398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5961743479487045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4558709907005363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4518002123878477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7438445701364067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3770424870353444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4030059408047766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.562072264907525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1977521168831236, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1782678382628471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1270357066912187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48914898567776754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7637494661006118, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.254083647454418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10084788522227844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4401753154825585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6123213228992241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43057749292007025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21737146339274305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19972099106899782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4246084648598412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.964071248900307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1270357066912187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7637494661006118, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2306337204431808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0118967878924237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1601027138632967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.048931184332565936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5136424408065121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34639716743375587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6338715122638297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0868605082722946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8697454113433922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7230092346098973, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3346889648352904, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.409144144784027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3383180604687366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1993770899486917, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10084788522227844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8764652269416633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.208220216655383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7153381570574466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09907920853372709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0240045015967238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29386170757554075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3439236173446265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07854079502288977, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.303937129447102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3002765099610826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4338500790700002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4910723475062266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.216752914686928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974515574863868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26735205984570803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07854079502288977, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6928298336846257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.005526520018637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3602200626890202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.411274596813761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0559508835866442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.342749970219473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.557227497765264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0206033635465075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1420517653976772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9843425897620763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1655487043368764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6173932039269987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39589446613930634, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1300918136143165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9486052731731303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8612118403261484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3002765099610826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4549655395187593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0705534795732623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4969837018043455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974515574863868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9083038997721022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.11326857003278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7501868897457329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.572263385731635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5934824780835642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1601027138632967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8887129739065001, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2306337204431808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0118967878924237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8339218587839617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6779737876285492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.048931184332565936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7292663670699896, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7880312384526165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.834062505129074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.679335444329783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9130495028006178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8479176075060448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46501826429288035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7880312384526165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.020496266679649135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8479176075060448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.342749970219473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.430288787743341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.048931184332565936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24936997186844465, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4908879784934337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4779400287731056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6145683321300277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9072438403937686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23783105216327627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.553677709173697, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1765865247135197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.023334607983986677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172965050087427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1769403373195257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7637494661006118, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5945892218884046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8054527386492258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1420517653976772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8479176075060448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4711097057743763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9219254530113963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1731837692438531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5421992276312393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5931074018672442, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714238845019967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24276844035502143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0118967878924237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.842830252414759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2148813182484495, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33193185488215116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46879180003886317, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6928298336846257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9486052731731303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5378578310143243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08815240630436866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4338500790700002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9820474084261157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.361699689069828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4198817232364243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0835006420778854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6804758406693027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.234473358594864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4441789555588105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8518070968465383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.589169825203061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6975107424799035, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0843520099019646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.834062505129074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.679335444329783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1786346713909066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7153381570574466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.316079823429087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6570707179411799, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4463253375398395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6290598421849123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38249363300396066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4401753154825585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5543703872992782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7605627484233567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8599688948994548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3230130913125397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.371116423399545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2767890984984747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3209262776762785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4043962209644105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7039429853826589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1010311915277387, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.231597541352637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5667868555890059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1655487043368764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5421992276312393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.477770420582707, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8599688948994548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.470342796799718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0832374220420102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5273709667195852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8756532571206825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.411274596813761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21223092055949455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6928298336846257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1598110349636508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.374777851949497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2746376756005138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8552677690444084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8917344270640102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6077167935880692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6758633763521114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17095631677672918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3002765099610826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4338500790700002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0705534795732623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.052114618037801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4974515574863868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26735205984570803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.643627683871526, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.097579625188195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.51537789533223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1420517653976772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346539089272586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5199043726701239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1655487043368764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5582802598006906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.793557907506297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2245344538162724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8963164738557972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6423747721268125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21549156889897303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.874374959476894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6760611716482368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1255742181108097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5609522380311974, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2306337204431808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0118967878924237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.199176678330108, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9551843190727185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5953152168644786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.681286439490796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25955845077975115, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.060779651097473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.762767726070341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3002765099610826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4401753154825585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.362600098257639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6123213228992241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26735205984570803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2851169373563678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28818531289808114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47723107004947796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.551125543697607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3370116229995968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2306337204431808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3760101534367865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.043169837571554306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03618766879692603, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29278330341139014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3152562373741554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.342749970219473, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7626518175730885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9227932842413318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4484356533453865, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2847237877125046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6916317792910815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5415212527247992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7306064234218547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.444258322203514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6880293500932168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.740052537224236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.882929970337543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07902198010155012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7857605359916695, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8599688948994548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5279326197946212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3013279579469244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7363261069087121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6550394752112048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4043962209644105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7345985687113945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7060382046461033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9788699600059046, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6532178917790716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992850103212502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028377234683518493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0817662675851896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8479176075060448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9723038084349525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194126437497173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5822805264087587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3716160288488792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6386473697386649, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 1
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9907
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5460234505169779, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4202455010004147, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2599315395710472, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0217803350348902, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.34217696048684, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5090792561733075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.755828171114441, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.27737729589166, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.03989582907882089, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.34132733710448193, enabled: true}
champion:
  fitness: 10
  generation: 1
  genome:
    id: 112
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8877038049871284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1338899076829021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1637780558236379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5487061991490052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9537685083021894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7824408118878028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.090183239324322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5431207901170816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2907399645127664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11911416286794418, enabled: true}
history:
  - [0, 3.0415918442928525, 0.0352115628122302, 0.3057162797439417, 0, 52, 1, 6, 10, 0]
  - [1, 10, 0.13373570039628638, 1.0371737470545261, 0, 112, 1, 6, 10, 0]
  - [2, 10, 0.18094242807920438, 1.0937634834700587, 0, 200, 1, 6, 10, 0]
  - [3, 10, 0.10813294159424061, 0.9967281001641854, 0, 300, 1, 6, 10, 0]
  - [4, 10, 0.10930834203679658, 0.9962369240314412, 0, 400, 1, 6, 10, 0]
  - [5, 10, 0.10026658812793324, 0.9949636903719099, 0, 500, 1, 6, 10, 0]
  - [6, 10, 0.12267087490355594, 1.0107194166449933, 0, 600, 1, 6, 10, 0]
  - [7, 10, 0.1187037069699728, 0.9996095845715922, 0, 700, 1, 6, 10, 0]
  - [8, 10, 0.1399054889302991, 1.0152265940227077, 0, 800, 2, 6, 10, 0]
  - [9, 10, 0.2438588182235171, 1.2356723106922318, 0, 900, 2, 6, 10, 0]
  - [10, 10, 0.19080348616086631, 1.1110848815809233, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.15043783921733447, 1.0217510970923134, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 0.2634501114994551, 1.2000530994556597, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.18588010580828407, 1.0199442274134902, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 10, 0.4580890386376538, 1.5735213648452717, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.39340419070502963, 1.3935262713448955, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.33684359227880917, 1.3068113537141348, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.3263723459756782, 1.2231338154559221, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.3505738705690121, 1.3050247599782498, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.47974315368492176, 1.589774027316333, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.5216366808253021, 1.5965890458893282, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.8173032994246351, 2.3501473960330137, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.6443866347840634, 1.852540984906025, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5129777242950712, 1.6074508396367753, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 10, 0.41315322209690714, 1.530291604619461, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.6121765615261393, 1.8002526506713172, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 0.3867587634062428, 1.4578139295891803, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 0.36013636551467504, 1.219106014841712, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.5345580006520506, 1.5238518335815512, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.3444150006839243, 1.2486980097596299, 0, 2900, 1, 6, 10.01, 0.01]
  - [30, 10, 0.5171793870041661, 1.6892405127175838, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.48256763815966686, 1.5246236045809733, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 0.5716578610562664, 1.5550799182330655, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.548635842839611, 1.806097110110806, 0, 3300, 2, 6, 10.01, 0.01]
  - [34, 10, 0.4707250479553287, 1.5490159386385334, 0, 3400, 2, 6, 10.09, 0.07]
  - [35, 10, 0.3122545212424631, 1.354794359873759, 0, 3500, 1, 6, 10.13, 0.12]
  - [36, 10, 0.5613276474492224, 1.6569043298026225, 0, 3600, 1, 6, 9.95, 0.03]
  - [37, 10, 0.527360433922973, 1.5984440047261474, 0, 3700, 1, 6, 9.8, 0.01]
  - [38, 10, 0.4838053258174554, 1.4564778922881016, 0, 3800, 2, 6, 9.84, 0.06]
  - [39, 10, 0.3440567873170247, 1.3221543120316888, 0, 3900, 2, 6, 9.88, 0.08]
  - [40, 10, 1.0075573537330638, 2.1111971171891546, 0, 4000, 2, 6, 9.97, 0]
  - [41, 10, 0.6519442604556416, 1.9688929612897001, 0, 4100, 2, 6, 10, 0]
  - [42, 9.623941589331015, 0.2846114829077344, 1.1930520633102915, 0, 4245, 2, 6, 10, 0]
  - [43, 9.623941589331015, 0.2070600459385398, 1.0568281104333224, 0, 4300, 1, 6, 10, 0]
  - [44, 9.623941589331015, 0.3626388978654536, 1.4934605265066299, 0, 4400, 1, 6, 10, 0]
  - [45, 9.623941589331015, 0.4558254876611861, 1.5451606301103251, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.4913336065953008, 1.753056521727193, 0, 4659, 1, 6, 10, 0]
  - [47, 10, 0.16690274460875032, 1.02825494272106, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 0.4953610060171308, 1.6992499373109187, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.5470753581699372, 1.5484907402992385, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.33563325482978795, 1.2887594652997025, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.44548471286896335, 1.3212261664839482, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.5470485787680535, 1.8520938395283975, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.570061080832129, 1.5563423381132215, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.4382261318635402, 1.3577980236614668, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 0.4588481132578653, 1.52471906274332, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.4311106772791872, 1.5714373936279002, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 0.4110715073281039, 1.3987022147298251, 0, 5700, 1, 6, 10.01, 0.01]
  - [58, 10, 0.7617664909500896, 1.8844186518837054, 0, 5800, 2, 6, 10.01, 0.01]
  - [59, 10, 0.5116235259992442, 1.4319732375203378, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 0.3017480949415736, 1.1934877413559404, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 0.37568960141798047, 1.370534177874384, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 0.3429140929653224, 1.4758461435601136, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 0.3171703335653318, 1.2604617052906937, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 0.36174546882791764, 1.4110733790890349, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 0.5107494423608959, 1.6978295805787733, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 0.47193170068933754, 1.627054768882597, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 0.5433280842325943, 1.8889976927143308, 0, 6700, 3, 6, 10, 0]
  - [68, 10, 0.5840516083259508, 1.7991495058802693, 0, 6800, 3, 6, 10.01, 0.01]
  - [69, 10, 0.837646785694005, 2.327976228013857, 0, 6900, 3, 6, 10, 0]
  - [70, 10, 0.6706357080818267, 2.0805715353111713, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 0.21725692123862728, 1.2528635906249659, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 0.5381418565216632, 1.8553157847107724, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 0.24969537465601102, 1.2271782563604738, 0, 7300, 1, 6, 10.01, 0.01]
  - [74, 10, 0.6635934547356317, 2.150924663892085, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 0.45744751089900276, 1.598634536548041, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 0.3573543103239607, 1.619920709963831, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 1.4133656631243634, 3.0307646773129573, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 0.728242794337511, 1.9964486227221834, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 0.8130918611237186, 1.9319470667376486, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 0.5921948741531778, 1.7354875000595493, 0, 8000, 1, 6, 10.01, 0.01]
  - [81, 10, 0.6446815206864729, 1.7798057926529998, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 0.374912441308365, 1.2708440961097913, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 0.5582015047671591, 1.6093607749747834, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 0.5919789416781186, 1.7043209586088275, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 0.8164048157490161, 2.1492438967651486, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 0.6848032237159509, 2.0807347094743984, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 0.553346250330289, 1.7521528681100846, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 0.5825296562209973, 1.7565539011159432, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 0.5321021786198823, 1.5130771645754792, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 0.6978622624791514, 1.7504472182911388, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 0.7624464423536019, 1.6481998059234437, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 0.6733961171665348, 1.961764257471801, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 0.9540245958255353, 2.3520342325808983, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 0.7404638236419748, 1.8444002853629973, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.5704989896144523, 1.7148256502835117, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 0.7887485580432444, 1.7552754872863956, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 0.5958601220953046, 1.5857995166109993, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 0.9306392090163068, 2.173992246914851, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 0.8987730703390591, 2.4333284158816264, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 108753bb04118557
