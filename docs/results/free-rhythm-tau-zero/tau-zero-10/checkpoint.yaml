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

rng: 14618634068626451665 1752815118255869586 6403270884313430950 8945685130704077251 1510451164104960590 7585528622214179625 12217002012343182312 487566298057710573 341692268493870812 2363196320619056160 11108725409730398248 7179230893829589457 13190662151582117332 1320173423126308952 15116089141464703739 3655104945970227862 15222375803476138711 16867022821883613891 4158514599059990355 13385583099951023295 5329102603188703954 12963150018445570209 7338514470725138255 7559291582252844647 14751004188691900350 12135084302208292078 8318306982567977505 18174123828884474131 7491880203027173004 13319585646801429681 14637569501681235514 8461239323365596935 8493976741554873462 18438782231415933795 10141672859772225819 5333823866789399224 12597348455626423719 14033917856739431140 16497327237347780934 11596692845968934505 10502955978939280925 15801875570176686805 9498438965316566119 8152857625853748491 12009381053725170063 1133334075758265068 1278675449810462641 3839492045877394080 17887070300085959353 17166683088765427297 13876382116198386420 17655428062319817475 1786205332208359771 13192181982752126955 4954462182149341333 9865154456456965606 7429022761306242627 14714477550146830189 6866955937694159308 5059208024518086235 4241285533528813687 7145616475948035858 17262284256437966708 9176025509078443204 2780926018505665305 3258191668812686305 6600810690520513687 1596446649844741947 8480164175363265587 14589290356592872580 8463086654692383962 1590131799337066433 5934530621109829088 7548456647158707545 9588174100652390909 16512380468053618774 8309484489632457631 8793122351575518886 845646702171902030 5161632518279013074 16768945167300141679 13117452851879839736 16326667031071039825 11437218014506922757 17745704635867210202 10427155789740586932 8273490766438109513 4726040936904531278 3438298642128252000 12611183408101511742 13571292233844842185 11782445344668879836 4366440380463487591 18441530158992189324 11574513300319616647 10865273948556692990 2538894975430998861 8172226548302351720 14919035326336347692 15059652600481329929 13635322012583606447 5405067249549819501 8505282974397682216 5249033594161692883 2306576402267259958 9414188425906155057 11967089025730325362 9693005999265597537 3118770859751854464 12853669875037417957 14416017823468247325 3785419229853898790 7307036823065660594 14373253448985599658 17663393272288615238 9976512517249586296 8565510115626847619 4798099563744582023 9582154571836163968 16246324965607034995 9407950803866724413 3040670220197876019 5538748735954790765 15903424598169280587 4946687719026182147 9226903007999206963 8615284882694257781 12439880422804628975 14832583937074077902 14833911649206797151 7145695017848262071 7493635399964395910 14180267390112297533 4579651154192888899 12244270361028956230 9322604859760484634 7520381314599261595 17342376604151231510 2650561927794379367 17363924561826116528 12171464912286025948 15609690461041434343 11597638687229925900 157083877936529711 8142662878942763854 12720219988941585739 5183042352213135631 6746320284399758199 15160495309905330640 1842325452393164364 13472557907240877443 5511225811819402603 4853108762457125574 17533680382117060510 10776006155114586007 15382362999061687895 13229606611794688418 4652928377383357620 7956503390772252822 353451403067713303 5671865901317058527 17698491438508368115 17487870448476554709 15233912613554209711 664279428095543470 441324344824335322 7900531349056825226 7579245033049600374 5702181072684392001 13877420119769125112 7523661388800316115 8991830269528999925 5339515472820958046 6169458199311135890 4616393662038450146 11438016890800212315 16515437262404615758 16684486134421941975 11801750263745591274 17437039927261095550 295715117876514379 2246048136104392239 3325222555399324594 13015307711478782888 13662645851136180935 12651833147199891636 16447596604393787080 12970391277873174650 14124102466845218694 17116060323981883708 16328043753445516740 1670906681739052408 386903453553983946 8111560413919026876 10926307193758780255 17138173714622218484 17899620986756686915 18142072077404960469 10121871697875343952 17740429669741033330 15104899200282640695 7518322216397039164 4240430314885633770 6719276767519730175 7595138840848598680 11914696780619129359 18364017396077762329 14487579926777026032 10236463528644419344 13374974409316893939 9866056295961802804 7965586679084317184 13910586301923065016 639556279518323698 10690857199920488805 17793597184407776290 11051243714531173650 14978840551244229417 8512504806442802725 12408132021061660032 15238594414601093157 12393024814925865763 1645444563246333448 15747685940792137589 2058647689840473800 15444425354560607831 3739453634484147933 18332671458368245861 8983572027762458176 17465918784354526646 3034834064637701522 10119641515742435909 4473165298203761839 3552184677918057679 14019278209196058668 13135117066515134123 13791677982714149118 15794461607818780053 4483944559786585978 17831556311358399309 15592439041575214491 11506423621715439308 17856536903292671474 820145741289008602 3981966218611199397 269667728300857605 6899158223989396535 7155176369767723466 17488307397689989654 18415083088569862944 10658858992810738170 11282252700878432099 8423337320510388103 2050029829306452111 15724136048704824829 17954963552301496939 6305480348362463494 17435951281137578970 17958156891079892407 17140971727765015947 17650649142154094989 2739626614785606291 5153659865844596738 5071456182492988175 9501431669788602485 6408495647615576268 11946708779794189155 15557235852094802509 12856195209686643338 13780445771844128812 3322737436822500961 11683992760639489605 13293837912114061271 15512923347352795323 9731378261084203221 15389567904403573345 1511165133523176659 17033453664543659152 11318349695941591596 4465288666361634592 11163290574783227755 11504720966252750290 12657346091326351861 14906102064067169153 4461568388960008828 865734434305256100 15629988770221482083 3338134507761417973 11553541490917488192 11566337485945030432 7047031185198378555 4757586520320310146 18412656469724700826 3850572118622836427 18348613215319240955 8548574134799153904 182095769036645687 1541625064908245831 13293462805082994698 2842176435965671136 12318944069754201885 9665548998997805111 15409925388783349849 14075456042228141021 14876730424678949532 6219032396881562462 17653300924997280750 7296049756319234447 3367408405039148602 1372547656387084792 17131378518125133738 5604709995799814614 161
next_genome_id: 10100
next_species_id: 154
threshold: 6
innovations:
  next_node: 14
  next_innovation: 31
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 13, 28], [9, 5, 21], [10, 7, 23], [11, 7, 30], [11, 8, 25], [11, 12, 26], [12, 8, 27], [13, 6, 29]]
  splits: [[1, 8, 11], [2, 5, 9], [2, 7, 10], [4, 6, 13], [11, 8, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47791169801483574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3381371177858004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8096795505019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.983266985565916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5078507140772848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7279999170209078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.045817165562782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4994685632469116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.803538987207023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023788038006108375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32400643369139387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.233101780932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.468997038477973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0023082021561779964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0038057847196804, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.913423350988954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4629871940822685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8096795505019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.983266985565916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7792278738672465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7761533346186226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7690125679698628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1394182967704483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5838892333343935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5695583829924596, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4214276028427351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32400643369139387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2330235215458138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.468997038477973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4673360727096537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9884033617122958, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.1061176357819815, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7011548184431728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.461785065318207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8096795505019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.983266985565916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.461428578900787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7311453837760341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.045817165562782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4994685632469116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.803538987207023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5463842977998251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5069827161177498, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32400643369139387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7445499518268374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.468997038477973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0023082021561779964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1379046182334804, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9968349587192746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.613768010433168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8096795505019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.528058885294521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5078507140772848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7279999170209078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.045817165562782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4994685632469116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6965389972497757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22683585777851323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32400643369139387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2330235215458138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09350949209559123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.041248220399379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3342815424056762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0023082021561779964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0038057847196804, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.6451995454576716, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8327607083178676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.613768010433168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7710093216659333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.983266985565916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26639743617186507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7311453837760341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.947236050151158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8655660140726973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4283949410798248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4214276028427351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32400643369139387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1187130987058898, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9492477561295869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.468997038477973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.039609730128278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4395561166968815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7735006290797442, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1873920249350634, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.3252132312367286, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.540616079513849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.613768010433168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7416881081393565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.983266985565916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30151215470150755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.756547676776071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7690125679698628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4994685632469116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.803538987207023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1506792793389122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4214276028427351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4952007628919457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2330235215458138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.041248220399379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.923107334671807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4673360727096537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9884033617122958, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.8719185772039724, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47791169801483574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.537869853377171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8096795505019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.953165667122536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5078507140772848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2986795733196954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.045817165562782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3992302570085733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.803538987207023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5463842977998251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5069827161177498, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4146931460511059, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.534422312008934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.468997038477973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3801765075078647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.050134102662574793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9884033617122958, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47791169801483574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.888888774776113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.426375767421933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.983266985565916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5078507140772848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7311453837760341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9516576604859407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4994685632469116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.803538987207023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.643659587545686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8865601213040775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32400643369139387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.534422312008934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0455971181271226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.041248220399379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9378130493169822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9884033617122958, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4605901366181218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4629871940822685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8096795505019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.983266985565916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7217833340603155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7311453837760341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.045817165562782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0233299023965174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.803538987207023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5463842977998251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5441994380226218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3139599013685892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.77716704723665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.872903030159287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7557663115531743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.808938641950796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0023082021561779964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0038057847196804, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.576297841126635, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47791169801483574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1663157989261674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8096795505019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.14814496601682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7919506426979086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7279999170209078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.045817165562782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.328119543757132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.985603885639321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5463842977998251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32400643369139387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5534562614682388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0368002443709754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.468997038477973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.050134102662574793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20211239231050648, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0038057847196804, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0455504412212835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3573888531844541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6635991297137773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4782580276378867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6275066871044293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5637514249960127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8117655163557203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8408382386350097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7725749500701325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2001418561947406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6702773596928965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6911878201570384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.657369948623402, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5009131417043611, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0455504412212835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3573888531844541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7859082574644056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707245174297605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1981103228298435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8117655163557203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6772161135464483, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8906523767114869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5740770292317341, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6699179505543897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6702773596928965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3238734730851967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587041944881033, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5009131417043611, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8956451473522851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3573888531844541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7243663400084088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2518261445822125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707245174297605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1981103228298435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8117655163557203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8408382386350097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0028301280210223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2958462662196435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3238734730851967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587041944881033, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.0943363816230296, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6791687314394576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5816180070538057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.030459457186360617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2518261445822125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07915873797170647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1981103228298435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6256067369804201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8408382386350097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0028301280210223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0293167666082648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6702773596928965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3238734730851967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587041944881033, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5009131417043611, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0455504412212835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3573888531844541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2518261445822125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707245174297605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1981103228298435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8117655163557203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8408382386350097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0028301280210223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6309920156307068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4741079058092895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.000388587451554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.051909124406265, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5009131417043611, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0455504412212835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5238689122433181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2518261445822125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707245174297605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6497832513499877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19947488241263567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8117655163557203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8408382386350097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0028301280210223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9275607366786875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5833409765280815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1973035314845055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587041944881033, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5009131417043611, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4515205670055178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3573888531844541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.361050119546826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9927510543498707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707245174297605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1981103228298435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.866897713856917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8408382386350097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7156253074108354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5275319628311878, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6702773596928965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3238734730851967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5962118368158538, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.686629080551167, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5009131417043611, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7153028194535839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3250490901334524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.891361515002412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7616294100227177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707245174297605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1981103228298435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8117655163557203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.243130234754074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5639234199076617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6221403415745148, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.24512675412828513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9062071222163484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21728585697969366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6702773596928965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9642555466067373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587041944881033, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.8727448315150195, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5009131417043611, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0455504412212835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3573888531844541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9876346047049704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2518261445822125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707245174297605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2536077076089192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8117655163557203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8408382386350097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0028301280210223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9456658631395976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1960186515524318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6702773596928965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6991341617963589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587041944881033, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -1.2637766527690597, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2832779108366908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5820684403297369, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7809482704712218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17501889363084389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2737883403898158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4458943245356166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6707245174297605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.323817075165838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031447811429525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8117655163557203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.8408382386350097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0028301280210223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11817173546530535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6948918481703417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8032361220257074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6702773596928965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3238734730851967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3587041944881033, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.9809953046760889, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1360667745677266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.599006200977452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.096309612086774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.993791648338914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19737034417034033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7445127661659043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8065191566142926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4435142936744643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28913064070056815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9201059619338494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8038691901884215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.016043809452694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6309017274696131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.070037809271667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4050483942984957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5510737718410434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.035694654974331, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2598847896382315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2409410772381515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0631862838225314, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.3625553697373831, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5100091495053636, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0548497224559836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.599006200977452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.390680515138642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.993791648338914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9991670945929496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7445127661659043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8065191566142926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7643119948943378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28913064070056815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6891343248245003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8038691901884215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.016043809452694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6309017274696131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8529556205147475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.304199892522507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.122341410093609, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1503048264160054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2598847896382315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.147275551615386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0631862838225314, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.3625553697373831, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5100091495053636, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0548497224559836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.599006200977452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.390680515138642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.993791648338914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19737034417034033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4043744060683865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8065191566142926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.069936295192869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1416984628673236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9201059619338494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8038691901884215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.016043809452694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6309017274696131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8529556205147475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2199879736821755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5510737718410434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1503048264160054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3300284181101526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8083983069651666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0631862838225314, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.2772215214465015, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5100091495053636, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45339484600668234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.599006200977452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.390680515138642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.993791648338914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19737034417034033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7445127661659043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20522154021330508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4435142936744643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28913064070056815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9201059619338494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8038691901884215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.016043809452694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6309017274696131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6330554751358597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4050483942984957, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5510737718410434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1503048264160054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.724259962798567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.147275551615386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4714444385185734, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.3625553697373831, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5100091495053636, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0548497224559836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.599006200977452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.390680515138642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.993791648338914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19737034417034033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9643821327503956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8065191566142926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4435142936744643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28913064070056815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9201059619338494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8038691901884215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.016043809452694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6309017274696131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4048208091824348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40498325583708317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5510737718410434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1503048264160054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2598847896382315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7306846617053657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0631862838225314, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.3625553697373831, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.7206821876117896, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2398015130436082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.599006200977452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.9976993497021627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.993791648338914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2937263147488863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5059212946795935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8065191566142926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4435142936744643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5496054968113818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9633659823344881, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8038691901884215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.016043809452694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6309017274696131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0905215504950527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7587736460708565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5510737718410434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1503048264160054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2598847896382315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.147275551615386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6030038172835386, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.3625553697373831, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.5123750723328989, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4548198149256889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8348047034074133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46516529232753845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6518536498735843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.403359583835158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0706681588326919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1327821758883903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.367998708876933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1757726216352119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8473015883596235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9477782784715132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3096963763172762, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29408983008182643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.117143706213766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.31122967193804013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3198299361850432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9635440924893777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5309494520132666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.805947243529399, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.5276898288419787, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.7564939358552971, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5480784042492052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3216086922907584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3398520767697357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.910043216435732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1714148099251807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0706681588326919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6540741283894487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9152479007611733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1757726216352119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30248819475844624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9477782784715132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5472311570370396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7079911675857657, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.117143706213766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36702100038604485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3198299361850432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0761516027389715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15808702059613594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05859532126056921, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.531666669028731, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.7564939358552971, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4548198149256889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8348047034074133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0389656837074894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6518536498735843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1714148099251807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0706681588326919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3865283500542458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.819902487816494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.014486669292843868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30248819475844624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9923747132286875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.972629422885789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1978825548906507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7079911675857657, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7460819418740682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8812266362702583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39115957330568074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0761516027389715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15808702059613594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05859532126056921, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.6643289032551887, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.5055799371202139, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4548198149256889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8348047034074133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46516529232753845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6518536498735843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.403359583835158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7737748284671102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1327821758883903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.514469351912682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1757726216352119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8473015883596235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5901741703212138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6247982363259854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3096963763172762, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38740157822925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.117143706213766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36702100038604485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3198299361850432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9635440924893777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05066135960685275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.805947243529399, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.531666669028731, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.5055799371202139, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4548198149256889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8584622480052038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46516529232753845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8712165523146482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1714148099251807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1629378257939621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1327821758883903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9593403847597097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1757726216352119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8473015883596235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9477782784715132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0275669762813635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13218315010209358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7460819418740682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07904689783595015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3198299361850432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.586192864179815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15808702059613594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05859532126056921, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.7137957378517137, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 2.0105335669449187, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4548198149256889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1268393647214237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.46516529232753845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6202468641065171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5537219988533235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23323417578667827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1327821758883903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.367998708876933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1757726216352119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8473015883596235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1752463455238401, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9477782784715132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9691042958410525, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29408983008182643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3623032715405614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05300264817668876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3198299361850432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9635440924893777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5309494520132666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.805947243529399, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.5276898288419787, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 2.572311732712972, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4548198149256889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8348047034074133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0389656837074894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6518536498735843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5119043902345926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5718873993694624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0563011247454432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1117035584940167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1757726216352119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46860476462990786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3615073149782744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5472311570370396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07958008216475632, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7460819418740682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36702100038604485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.005826637855519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0761516027389715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15808702059613594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05859532126056921, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.531666669028731, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.5055799371202139, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1925518369510426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3632873236655203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1173187885452196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1589875489789474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8291485708390047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5025788082060907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13204400079533246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5595968827839752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5780183894123422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6093526897362962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6082370321294053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2617822669428515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8481124678613061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5042652522926961, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3020072010272559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2690011093326254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.326585068499458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7516461119757596, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.5896718452126064, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.1632343142526156, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1925518369510426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.942848557740302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3658963940894682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01738625040978037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2524674545556789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18651857932327065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14720496518382875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.238859165718567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06848735282442597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47917280629736725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6082370321294053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45754445311776565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8481124678613061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5635610887812952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3020072010272559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2690011093326254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1681992656100713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7516461119757596, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.5896718452126064, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.7096226878247478, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1925518369510426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9607917206331296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3658963940894682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1589875489789474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2524674545556789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5025788082060907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14720496518382875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5595968827839752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9221437660729137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6093526897362962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6082370321294053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2617822669428515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8481124678613061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5042652522926961, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7463139336998401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12971147848729614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7064230617351667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7516461119757596, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.5896718452126064, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.2865575385172634, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9887362688921795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.942848557740302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3336561530965089, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1589875489789474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6142380838965524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5025788082060907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14720496518382875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7540622395737582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28206609687922285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47917280629736725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6082370321294053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3069297979827342, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0179716416836286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5042652522926961, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3020072010272559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2690011093326254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.326585068499458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9051974666272986, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.5896718452126064, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.1632343142526156, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1925518369510426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.942848557740302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3658963940894682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1589875489789474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2524674545556789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5025788082060907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14720496518382875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0780279727890324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28206609687922285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47917280629736725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6082370321294053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45754445311776565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8481124678613061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07611105523235473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3020072010272559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8571482158479111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.326585068499458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7122940859553226, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.1091274043801367, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.1632343142526156, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1925518369510426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.539570530550597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1173187885452196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1589875489789474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8291485708390047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5025788082060907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13204400079533246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9106038892341106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5780183894123422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6093526897362962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7339074093558624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2617822669428515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8481124678613061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5042652522926961, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3020072010272559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2690011093326254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.326585068499458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7516461119757596, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.5896718452126064, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.198719798601863, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6808451249202446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3632873236655203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1173187885452196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1589875489789474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2524674545556789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5025788082060907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4832175752770058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5709876724728209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1784327645030312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323872723100989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7964315606110195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45754445311776565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8481124678613061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5639298522721486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0906794625745952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9538234475069287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3089354131190031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7516461119757596, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.13922591405358398, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.049983209020981745, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.397805131702796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.205780189915729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5903301703616246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.055744339654911934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0860383073413369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9305976405025895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.680949778878888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7014784340638263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8253793054993919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6193467717728132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1236356848199016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.017571237232559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10355400011633475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.424983211129795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8479984672239365, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4662744752928802, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.397805131702796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.018592912286104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5903301703616246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32401843975384076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6678133238992823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4599654066522176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6336608523365586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4687811039199241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.772100080371782, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6402959093996294, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08350770570803268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2119996744740558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10355400011633475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0482820077534862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6381920789847837, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4495788572730317, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8518907068855914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.205780189915729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.454272561718029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2367785820071335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7464198997803386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9305976405025895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.680949778878888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7014784340638263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8253793054993919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6193467717728132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6610382530726155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.017571237232559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.634325358784508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.424983211129795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09676594980048837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8479984672239365, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4662744752928802, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.844403135624651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.205780189915729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5903301703616246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.055744339654911934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0860383073413369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9305976405025895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4312417858739466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8935055128515252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5468623843144103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3084550597514255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4736260566478647, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.017571237232559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11513869837718686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8461604490083867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8479984672239365, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4662744752928802, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3402047327621225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.205780189915729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0616777839794973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.055744339654911934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7204551336033698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9305976405025895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6336608523365586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7014784340638263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.741183942712855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9889197945513951, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.079493172859849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1236356848199016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2119996744740558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7359384068945766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0482820077534862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6381920789847837, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.8204749361683206, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4662744752928802, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3039440440434806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.397805131702796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.205780189915729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7462934547741957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.055744339654911934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5702182573006631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.347644190797783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.680949778878888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7014784340638263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.741183942712855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5152568947485598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08350770570803268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.017571237232559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10355400011633475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5484009127350036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3200816545559132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8479984672239365, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.6724047411812881, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3048395459847826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.397805131702796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7892175965403276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6575654973466665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.536357331787896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0860383073413369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9305976405025895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17574601515324134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7014784340638263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.741183942712855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5169782273184698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08350770570803268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2119996744740558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10355400011633475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.424983211129795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1995637165930604, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4495788572730317, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37132372294694604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.397805131702796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.205780189915729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5903301703616246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32401843975384076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8781297156963397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4599654066522176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6336608523365586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7014784340638263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8253793054993919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3626805590716695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08350770570803268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9217097485831072, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10355400011633475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.424983211129795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8206702161630552, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.9780954769323464, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.397805131702796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.692004257592999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5903301703616246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.025610474791080307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2802299489394986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1772209087673304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9305976405025895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6336608523365586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4687811039199241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8253793054993919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.666066516353748, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9716764046587139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.061391861817853, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2119996744740558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23486636465994826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5180728119500682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5030266997637924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6381920789847837, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4495788572730317, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.397805131702796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.018592912286104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.194947115708084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7738296396548894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7204551336033698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4599654066522176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6336608523365586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4687811039199241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.741183942712855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5152568947485598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05068945333757735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08350770570803268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2119996744740558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10355400011633475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0482820077534862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6381920789847837, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4495788572730317, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1500313271367073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.018592912286104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5903301703616246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.055744339654911934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7204551336033698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7022679528127658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5910518883322984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.739951224265096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4687811039199241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.537821354504991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5152568947485598, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7300543729109936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08350770570803268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.017571237232559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10355400011633475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.424983211129795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6381920789847837, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.4662744752928802, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2308427132379816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6227894454297203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.536539049102826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.005827611769962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32401843975384076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7204551336033698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9646750394364232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7699223622360192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3798306252357355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4687811039199241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.741183942712855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66600979989937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0253213936902166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.422813038550456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08350770570803268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.961897348839176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2086835600322664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7479941326372297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15188684102840608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5201303608471122, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.2062158386071136, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.2564361800024992, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05106341776071735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4831143670115132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.897550882183291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9147467472221722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273788419750188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6232045779904256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9274275881321763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5310494572381221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0813525292852746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.72419037124736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05289806085528226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3465762361331828, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.04625900016478275, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05106341776071735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1525719434786916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4831143670115132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48291066665204974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5193318012871124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.897550882183291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8891264516628925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273788419750188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13983138418945906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6232045779904256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9274275881321763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0438099719928364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0813525292852746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.72419037124736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05289806085528226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7389075946250108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3465762361331828, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.04625900016478275, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008885470546318247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4831143670115132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0691112502893336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5875394235044278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4755561033722513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9147467472221722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273788419750188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1641062128575042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6232045779904256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.54965663372876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5310494572381221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0813525292852746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.27947442570314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05289806085528226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9464895751336206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3465762361331828, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.04625900016478275, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4633375004685474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4478750195509019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2264072384550397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4521124409490027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8521722094498774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8804786405901744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273788419750188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1641062128575042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5803734734267861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5915546067900186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4861879024478997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3003903119761915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5908939447996113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.204698156676392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20116230642903538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.946707541480821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5446736686564129, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.2214605487047857, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2586573159371891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7687895325813785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.050593404232009975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.897550882183291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3464276352268112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4650371210015356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1641062128575042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5803734734267861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7577916400506288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5310494572381221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0813525292852746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.204698156676392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05289806085528226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17193120307760248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4634037455356348, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.04625900016478275, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05106341776071735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4831143670115132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.87439032652805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9437626350381951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5093011604449875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273788419750188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1641062128575042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5803734734267861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6833205195551877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5310494572381221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0813525292852746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.204698156676392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3986731178995362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27646005120543204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3465762361331828, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.961883152692418, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.2214605487047857, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4633375004685474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.698656763059788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9437626350381951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8804786405901744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.118865414777371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1641062128575042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6114984826231418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4236166388548666, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2715411425562639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5760518845908047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3013392942281046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.691405725906538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.667753265010926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02188397911949873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9464895751336206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6292822815638016, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.0859069060042343, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.6638677386918472, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05106341776071735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9308962075514321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8758708437326559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.897550882183291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8804786405901744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20781039428376913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5803734734267861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5915546067900186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4679113909161895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5310494572381221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5908939447996113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.72419037124736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05289806085528226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.401256301925263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3465762361331828, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.2214605487047857, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05106341776071735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4831143670115132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.897550882183291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9147467472221722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2334819547394624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7121838078823702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6232045779904256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9274275881321763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10815105804666697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5310494572381221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6849614290593466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6958502999619998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05289806085528226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3465762361331828, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.120982815861496, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.15146159906049456, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44112104637813254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4831143670115132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3759227618445777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.897550882183291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9147467472221722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273788419750188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5803734734267861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5082390227263742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5310494572381221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4787773508887008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2731683510651233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.544473693764904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05289806085528226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0222326876598367, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.7729331794565274, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4072069315203715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7567123997794392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6937447939988237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5885977427153315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4781224719685547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8768551710829908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7543134525177078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7482862252660578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9820796525284508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08256072700818462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2907023528639019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3456433497100246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5240785128427243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7306652910109277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08571355131195557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3688451382004103, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2920555129660821, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.8879680840740745, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.7769124865041765, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4072069315203715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22491778655826278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6449277929288293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5147652857058456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17720424239084526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13360929814133915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9470956514574236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7482862252660578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1970226232140475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27524044585604923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1368648093867348, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3456433497100246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4652278884500436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4108537005294255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27141177892392343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7583055772179172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2736940491709996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7508697015447268, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.8879680840740745, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.3109732309805754, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4072069315203715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22491778655826278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.851802036426912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.318815401257904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04398944224066942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524369398770807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5911845674371248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7482862252660578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1970226232140475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4639459995312054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08524375034930873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3456433497100246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4652278884500436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.502941304776484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27141177892392343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2515452540699306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2736940491709996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7508697015447268, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.18892396604913575, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.3109732309805754, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.276285549024899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22491778655826278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1367248450193905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.318815401257904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04398944224066942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13360929814133915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9470956514574236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.655832518529192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.034474246991928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6134108067007552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08524375034930873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3456433497100246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4652278884500436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7306652910109277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08477440410795434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0687083712264718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2736940491709996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4774451812622411, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.3806744419944161, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.3109732309805754, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4167398868045729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2573845002606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0303504189180648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.450602817087499, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1690941895417006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21793649264065246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8768551710829908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7543134525177078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7482862252660578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9820796525284508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18746221662905685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.701658659170654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3456433497100246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.46991984126294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5240785128427243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7306652910109277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.58903914165474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3688451382004103, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3854601787519173, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.8879680840740745, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.7769124865041765, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4072069315203715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7567123997794392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6937447939988237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5885977427153315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5693909984642289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3206878868584822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33221574088005745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7482862252660578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9820796525284508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08256072700818462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2907023528639019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3456433497100246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4800859328894578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7306652910109277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08571355131195557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3688451382004103, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2920555129660821, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.8879680840740745, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.39307251416812633, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8789526930825406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22491778655826278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5372613012966823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5714539147249806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04398944224066942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28559631730369395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9470956514574236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5826686441007394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1970226232140475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27524044585604923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08524375034930873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9365221375001391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8254417872477743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2322881224301035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27141177892392343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.016591443328303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2736940491709996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10356605764599403, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.8879680840740745, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.3109732309805754, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.64822374710808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22491778655826278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6937447939988237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5553867901290999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04398944224066942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13360929814133915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9470956514574236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7482862252660578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1970226232140475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08256072700818462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2907023528639019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23882734872086597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5240785128427243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9517522808636647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27141177892392343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2736940491709996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2615080517486117, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.7543870625085316, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.7769124865041765, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4072069315203715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1103727391807698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6937447939988237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2615366054905293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.259111048084249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8768551710829908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7543134525177078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7482862252660578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9820796525284508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06658299578412397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2907023528639019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18242035793368544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2526913072784807, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0275876991846438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08571355131195557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.652806642501988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4844078489792101, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -0.8879680840740745, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.9067276284225148, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32144436007599864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.7380497863474815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3724424075425397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30151215470150755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.776092850906118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5245003964106756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6849771077586457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5263296707696818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2205019350500701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9980406247085026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8436607198570762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7883352300159696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.467908237188635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7891670595525339, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.18375116332582409, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3848030997809322, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5506657195704265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6271987182466041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.7380497863474815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.31483039760176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8682418802590095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3407718167255257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5245003964106756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6849771077586457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5263296707696818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5119430565000258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5011073761772062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9980406247085026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.249945010511823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7883352300159696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6643402339561038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2989319420547134, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.053666145852221014, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.8163095842713026, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32144436007599864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.7380497863474815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.31483039760176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30151215470150755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0411774869859518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1949836701417151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6940148554191778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5263296707696818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19476153091274717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9980406247085026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8436607198570762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4417882952518182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7599706455148271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45273987318180997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7891670595525339, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.1027504802960064, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5084254583620147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.7380497863474815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6314245033573247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31738427566328126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0405691873252898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1949836701417151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1850182603731987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3963499207458137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25345092009886305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15361665243792122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8939823473882073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.063235245353157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4871019711799229, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23557102494984683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45273987318180997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.804526210967552, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.6497961424620966, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.39094155429386, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5084254583620147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.49849366425811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.31483039760176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30151215470150755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.776092850906118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1949836701417151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6940148554191778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4845107518932692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2843245827258529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15361665243792122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9980406247085026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8436607198570762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0665373029992322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45273987318180997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7891670595525339, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.6497961424620966, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3848030997809322, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5084254583620147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.186167840966935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7781701159654153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7048003613895962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.004164230985269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8971000350648732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6849771077586457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01896166142760336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15361665243792122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9980406247085026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.249945010511823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7883352300159696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12817480003411708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9026874925076698, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.6497961424620966, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5084254583620147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.49849366425811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.518201355572541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9590281923266755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4610223408727934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1949836701417151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6940148554191778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0619452872770174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9027834500185605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15361665243792122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6026912976517333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.045629571939858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.063235245353157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44680546747292743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45273987318180997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9026874925076698, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.6497961424620966, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5084254583620147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.41428724377709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.31483039760176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30151215470150755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.004164230985269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6296507650350756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5477043374858519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0619452872770174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6110788503789855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7463077495914049, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7888632319056583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.063235245353157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4417882952518182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7883352300159696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45273987318180997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8700125506712615, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.6497961424620966, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3690453568525438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5084254583620147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.49849366425811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.31483039760176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31738427566328126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7161056732922073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1949836701417151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6940148554191778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0619452872770174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9136174498814655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09451946228454378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9314067299422121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1295289198623022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4417882952518182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7883352300159696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45273987318180997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7891670595525339, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.9447242113354378, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5084254583620147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.186167840966935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.31483039760176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9590281923266755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.004164230985269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5245003964106756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6849771077586457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220591984844376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15361665243792122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9980406247085026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.249945010511823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6324792141526911, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45273987318180997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7279270377582102, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.6497961424620966, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.7825962588376091, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35492605567937735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.186167840966935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3724424075425397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30151215470150755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.004164230985269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5245003964106756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6849771077586457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0619452872770174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008220127211095885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2205019350500701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2032623323610117, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6691975639328951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8436607198570762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7883352300159696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8422659499202583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7891670595525339, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.6497961424620966, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5921033394525113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.886656545122477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25571623985387104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8329100163717817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1862271443007213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8969482740978023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524373592845661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026960594393172554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8675550582014473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28214438694741145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28983055755787346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6742814633684149, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7278790503161842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4134393885500238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1969251617515697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1221732445531862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2448808053379328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5492028975558094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5197784605225197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.305269737990417, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.9974735989477272, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -1.1185795796418136, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36252943926061365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7082658793845193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2790681986448798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8329100163717817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0024392827901014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.390683938708772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09977697911886751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8251273272957014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9049084592681298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5481932964491345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28983055755787346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6742814633684149, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7278790503161842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4134393885500238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6030837762515402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8624141404738314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2448808053379328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5492028975558094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8718167247013837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9904470659959084, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.642388852321766, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.1436848392502964, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5921033394525113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.886656545122477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2790681986448798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8555689903856076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1862271443007213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.124217146929735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2148050757797466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026960594393172554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8675550582014473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28214438694741145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3208198864930157, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6742814633684149, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6843068868952249, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2320873463091293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1969251617515697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1221732445531862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2448808053379328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9812933432306894, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.948109168907107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.305269737990417, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 2.815966737029253, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.1436848392502964, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5921033394525113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.886656545122477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25571623985387104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8329100163717817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1862271443007213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8969482740978023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524373592845661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026960594393172554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.176689498780396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7119744153697511, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10529554874109304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6742814633684149, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7278790503161842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4134393885500238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1969251617515697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8227197654841385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2448808053379328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5492028975558094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6943033666048644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12663675662609616, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.9974735989477272, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -1.1185795796418136, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5921033394525113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.886656545122477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4882334855968362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8329100163717817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0436985489681119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.707186745583758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524373592845661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026960594393172554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.404883758921042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28214438694741145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28983055755787346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6742814633684149, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7278790503161842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2323071717481324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1969251617515697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48216611412295063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2324490434822153, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5492028975558094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7692325476507875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4377413352804707, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.9974735989477272, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.7290092952406271, enabled: true}
  - id: 10087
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0455504412212835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7112600196592104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46366661254783953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8732259557289346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9196474814664328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2244376026861672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.611095713988085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.734316566560804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4070012568078005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1368598378390615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8645378220442826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.790458195884805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6060355905066472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6098760069758766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17647471201886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.605798589884083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19799540715123498, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.3787660881110526, enabled: true}
  - id: 10088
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.657840978871375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9937282367120521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6088768840944457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46366661254783953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4433536464998415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9196474814664328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0298002605994332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.611095713988085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.734316566560804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4070012568078005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4973194313846896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0251520336402775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17647471201886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4990785806712694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19799540715123498, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.3787660881110526, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18980785105431963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.234613062300169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7112600196592104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.292030945072271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0930052700075616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4433536464998415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1020777377431097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8612630056625075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.611095713988085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.734316566560804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5724434825669639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5651751160096136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23880281124605862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.516489795827613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17647471201886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.605798589884083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19799540715123498, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.3787660881110526, enabled: true}
  - id: 10090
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18733448694366805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5631038139583397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7112600196592104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9849072367888108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13279524365498502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4433536464998415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3881404924338827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2244376026861672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5097974373192115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4061776600966107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7994487314385388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.927506755894463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1534173170366988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4716452650224467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4731604518230782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.605798589884083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2296076215024357, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.978001759652055, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.6896674139337813, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.822566350088478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.628216325931458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46366661254783953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4433536464998415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9196474814664328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6974756366111188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.611095713988085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.734316566560804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4070012568078005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4973194313846896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15954454239919164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0251520336402775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31074939556360964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.605798589884083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19799540715123498, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -1.8973769299163719, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.3787660881110526, enabled: true}
  - id: 10092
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19822701378693397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0455504412212835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7112600196592104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46366661254783953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854766243412673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2633650153801388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2244376026861672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.611095713988085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0355970780600654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015871792679511443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4973194313846896, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3917845391837084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0251520336402775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17647471201886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.605798589884083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13795984819388496, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 0.04099355376002062, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1105722407943184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4327033976506602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2571396683990574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.723768624306325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4318207868019823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31912443486935055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5551329324861782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8409064415440151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9391974684762467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4399041068343554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1158105156855136, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.468694198483077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945606355154478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35870129111311977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16464946505980546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7730389590353922, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.42941307969341747, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12242545856137044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8750202172885504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7463969462331246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.723768624306325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9529100901632377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31912443486935055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1965505245104908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7556642042174615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.393913588236796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3852202410153813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6051008678487677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.468694198483077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6231983928313622, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35870129111311977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7516035929027229, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.6849904162030913, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28573652748970624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21080802505853402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4327033976506602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3955893482994255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7463969462331246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6566370856575483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9529100901632377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31912443486935055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1965505245104908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0766739051559564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6625368450485132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6051008678487677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.668758776543124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945606355154478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35870129111311977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.083760932120541, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.8969423220390653, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.6849904162030913, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10979374119368052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5682528243165441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.042303651097691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.723768624306325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5236653502163342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31912443486935055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1965505245104908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7909289010104699, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8332203844076096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6051008678487677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.468694198483077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945606355154478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35870129111311977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7730389590353922, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.323517299402693, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -1.699830513913465, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28573652748970624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9639794050394102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.704284373660628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9810923909672971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7463969462331246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.723768624306325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9529100901632377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.922619217745619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1965505245104908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0766739051559564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1357395624287049, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8332203844076096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3642377646282142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.468694198483077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945606355154478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35870129111311977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7730389590353922, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.6849904162030913, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28573652748970624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.945731488637357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.443499471875606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7463969462331246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.723768624306325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9529100901632377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3150833801073371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1965505245104908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0766739051559564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8332203844076096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6051008678487677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.468694198483077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945606355154478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29854635969851795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09136148901624142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1166439765845584, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.3552338585630675, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28573652748970624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0410490677174014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4327033976506602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5173583448120076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48008325067859275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6917119341713798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.723768624306325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9529100901632377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31912443486935055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1965505245104908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0766739051559564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6914023605895747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8332203844076096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26783464666808454, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.468694198483077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7945606355154478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4267531718026678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7730389590353922, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: -0.6849904162030913, enabled: true}
species:
  - id: 59
    best_fitness: 1.8443496911088832
    last_improved: 54
    created: 51
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009]
    representative:
      id: 9905
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 11, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.47791169801483574, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.1227265775597735, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.6488439055222286, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.983266985565916, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5078507140772848, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0535865222127936, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.045817165562782, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4994685632469116, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.803538987207023, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.023788038006108375, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.577639916758653, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.21321250439981215, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.171456302025253, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.061777195190675, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.33672479104147807, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.18436372049524546, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.03883303057034096, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2448418388575817, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 1.3830625916136268, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 109
    best_fitness: 1.6898265817498626
    last_improved: 87
    created: 75
    members: [10011, 10012, 10013, 10014, 10016, 10017, 10018, 10089, 10091, 10092]
    representative:
      id: 9913
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0807736750479418, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3573888531844541, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0207585966317834, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8083182056789968, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2518261445822125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.374709767634334, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.424993024646971, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2941805187239315, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3142561203609149, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8798328361781329, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.20625854831454404, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5443679216490526, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.06337947000200822, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.23032410501089842, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9665666516826017, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6702773596928965, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3238734730851967, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.407705879105817, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: -0.5009131417043611, enabled: true}
  - id: 119
    best_fitness: 1.6898265817498626
    last_improved: 84
    created: 82
    members: [10082]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0702317152141632, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9799206055761644, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3248465522993125, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.565960005276597, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1862271443007213, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7947236847409622, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4728703937851908, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7037035571837926, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8675550582014473, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5779563893235031, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.718982146100628, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6742814633684149, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8347886790626262, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6443701150414936, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1969251617515697, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2093700830001801, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9209183710359785, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5492028975558094, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9680352655206272, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5414633326128926, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 0.9974735989477272, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: 1.1475028000391674, enabled: true}
  - id: 123
    best_fitness: 1.6898265817498626
    last_improved: 88
    created: 86
    members: [10020, 10021, 10022, 10023, 10024, 10025]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 11, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0548497224559836, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3208189661100072, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.9352212792004617, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.993791648338914, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19737034417034033, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5944443088563458, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8065191566142926, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.4435142936744643, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7808103566829783, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5565102808941875, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8038691901884215, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.016043809452694, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.6309017274696131, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9230340164334316, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4050483942984957, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5510737718410434, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1503048264160054, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1453453406775331, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9147012922456189, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0631862838225314, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: -1.3625553697373831, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: -0.5100091495053636, enabled: true}
  - id: 125
    best_fitness: 1.6898265817498626
    last_improved: 87
    created: 86
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032]
    representative:
      id: 9935
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4548198149256889, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.5126260260156603, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.46516529232753845, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.886045718558271, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.403359583835158, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.0706681588326919, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1327821758883903, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.367998708876933, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1757726216352119, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8473015883596235, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9477782784715132, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3096963763172762, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.29408983008182643, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.24678907519028037, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.36271967430181257, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3198299361850432, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9635440924893777, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5309494520132666, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.7420520427062136, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 1.4861083708574578, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: 1.7564939358552971, enabled: true}
  - id: 130
    best_fitness: 1.6898265817498626
    last_improved: 93
    created: 90
    members: [10033, 10034, 10035, 10036, 10037, 10038, 10039]
    representative:
      id: 9942
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 11, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.47272896183450996, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.3632873236655203, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1173187885452196, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.2535767597929066, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8291485708390047, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5025788082060907, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.15589493194551846, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2728173735919005, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.44277747391146055, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6272940580731271, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5768925319200837, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.6082370321294053, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2617822669428515, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8481124678613061, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5042652522926961, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3020072010272559, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.2690011093326254, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4262659505401314, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.326585068499458, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6799127984360986, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: -0.5896718452126064, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: 1.2300481556441585, enabled: true}
  - id: 135
    best_fitness: 1.6898265817498626
    last_improved: 94
    created: 93
    members: [10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
        - {id: 11, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6336443080041085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.30865319395673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.20785453811051635, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5903301703616246, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.10749086205939615, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.015597281357142334, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1820158166071135, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3175240724900916, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6612441939332443, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4719879874724082, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.741183942712855, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.735244699551794, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5506422034661752, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8581073320597061, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.08350770570803268, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.925276527763894, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.10355400011633475, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.424983211129795, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7829601218250608, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6381920789847837, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 1.267592118264768, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: 1.4495788572730317, enabled: true}
  - id: 141
    best_fitness: 1.6898265817498626
    last_improved: 94
    created: 94
    members: [10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
        - {id: 11, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.28573652748970624, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7600559438349259, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4831143670115132, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.8193792538943545, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4647086827867093, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.897550882183291, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.44500484275626223, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9529100901632377, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.006080999896383665, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.42298363853756005, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6232045779904256, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.606223904141363, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.21097778733031264, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8332203844076096, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0813525292852746, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.468694198483077, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7945606355154478, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.06769411993632339, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2553872371901082, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3465762361331828, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 0.3421460485588219, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: 0.06592422616875333, enabled: true}
  - id: 142
    best_fitness: 1.6898265817498626
    last_improved: 95
    created: 94
    members: [10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7539166520966898, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4072069315203715, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.22491778655826278, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6937447939988237, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.318815401257904, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.04398944224066942, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.13360929814133915, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9470956514574236, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7482862252660578, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1970226232140475, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.27524044585604923, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.08524375034930873, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3456433497100246, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.866604852274215, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4652278884500436, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7306652910109277, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.27141177892392343, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.016591443328303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2736940491709996, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7508697015447268, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: -0.8879680840740745, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: 0.3109732309805754, enabled: true}
  - id: 148
    best_fitness: 1.6898265817498626
    last_improved: 98
    created: 98
    members: [10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081]
    representative:
      id: 9980
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.773019038543681, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5084254583620147, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.186167840966935, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.31483039760176, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9590281923266755, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.004164230985269, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5245003964106756, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6849771077586457, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0619452872770174, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.574358976666065, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7370354621905808, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.4541822973230087, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.15361665243792122, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9980406247085026, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6601944608554755, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.249945010511823, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.314433530585771, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7883352300159696, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.45273987318180997, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9026874925076698, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 0.6497961424620966, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: 1.3685752722863676, enabled: true}
  - id: 149
    best_fitness: 0.5120900553690019
    last_improved: 99
    created: 98
    members: [10083, 10084]
    representative:
      id: 9993
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0702317152141632, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.886656545122477, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.2790681986448798, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6103950194565958, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.179511763289524, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.232175978965534, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4685764024958057, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8251273272957014, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4636241616749268, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5481932964491345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3573212098131304, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2885424798600953, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6843068868952249, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2320873463091293, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6030837762515402, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0218135498395526, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.211182968680664, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1553159303576646, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.5197784605225197, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6089217620785045, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 0.9974735989477272, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: -0.1436848392502964, enabled: true}
  - id: 150
    best_fitness: 0.4743896532490393
    last_improved: 98
    created: 98
    members: [10085, 10086]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8106206360918716, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.886656545122477, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.25571623985387104, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4537637213667054, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.922869177706653, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.493482631107494, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6524373592845661, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.026960594393172554, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8675550582014473, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.03659665797955322, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1514327878350813, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.10906358992160459, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.1660096791561595, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4134393885500238, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5671658668622719, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5484621056942276, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1507717404895321, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0520043913433197, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.6074925871455696, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2213160014971371, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: 0.3904369387318224, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: -1.1185795796418136, enabled: true}
  - id: 152
    best_fitness: 0.4855492585745191
    last_improved: 99
    created: 99
    members: [10010, 10015, 10019, 10087, 10088, 10090]
    representative:
      id: 9915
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
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1774397980067175, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0455504412212835, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7112600196592104, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.8087839521900801, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.46366661254783953, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4433536464998415, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9196474814664328, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2244376026861672, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.611095713988085, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.734316566560804, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4070012568078005, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4973194313846896, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5251596404782032, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4729465457796995, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2564096999503692, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.0251520336402775, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.03640977993013131, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.17647471201886, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.605798589884083, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.19799540715123498, enabled: true}
        - {innovation: 24, source: 1, target: 11, weight: -2.4029713111076743, enabled: true}
        - {innovation: 25, source: 11, target: 8, weight: -0.3787660881110526, enabled: true}
champion:
  fitness: 1.8443496911088832
  generation: 54
  genome:
    id: 5476
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3446061680363196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7805104741470936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.195806280842629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.330965719063711, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.402074189009622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3392564687560744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6714798844363512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3049482837496902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9058595304008836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2801432460087145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1413115760968222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5778299843878383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8751141208696751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.323947178888961, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5128780847702016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7978846571829186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8242151714454861, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3310874371991554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7102489365652966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.167036413516283, enabled: true}
      - {innovation: 24, source: 1, target: 11, weight: 0.8250480521993468, enabled: true}
      - {innovation: 25, source: 11, target: 8, weight: 1.2402280074148586, enabled: true}
history:
  - [0, 0.46820635701072144, 0.00936195413670921, 0.06553368075830707, 0, 48, 4, 6, 20, 0]
  - [1, 1.6898265817498626, 0.07415081186028223, 0.22583465413003326, 0, 159, 6, 6, 20, 0]
  - [2, 1.6898265817498626, 0.21109736502386345, 0.3243370561063931, 0, 200, 6, 6, 20, 0]
  - [3, 1.6898265817498626, 0.3188409225918477, 0.302820518268164, 0, 300, 6, 6, 20, 0]
  - [4, 1.6898265817498626, 0.46116261818933657, 0.43176609962628415, 0, 400, 4, 6, 20, 0]
  - [5, 1.6898265817498626, 0.5572664782480903, 0.5042992572143421, 0, 524, 4, 6, 20, 0]
  - [6, 1.6898265817498626, 0.4959983475158562, 0.5086538772388617, 0, 600, 5, 6, 20, 0]
  - [7, 1.6898265817498626, 0.47729634932831444, 0.4455642316527993, 0, 725, 7, 6, 20, 0]
  - [8, 1.6898265817498626, 0.565586616291367, 0.5606969266592248, 0, 814, 6, 6, 20, 0]
  - [9, 1.6898265817498626, 0.5967814728109113, 0.548604756769404, 0, 900, 6, 6, 20.01, 0.01]
  - [10, 1.6898265817498626, 0.7030964998966464, 0.6183646808667311, 0, 1000, 7, 6, 20.01, 0.01]
  - [11, 1.6898265817498626, 0.631062658428124, 0.5951773710833902, 0, 1100, 6, 6, 20, 0]
  - [12, 1.6898265817498626, 0.6804053254242501, 0.620332774910487, 0, 1200, 7, 6, 20, 0]
  - [13, 1.6898265817498626, 0.7015729626713736, 0.6506375148345817, 0, 1300, 7, 6, 20, 0]
  - [14, 1.6898265817498626, 0.8181366290920138, 0.609742723787503, 0, 1400, 7, 6, 20, 0]
  - [15, 1.6898265817498626, 0.6518753058107772, 0.6286441184960617, 0, 1500, 7, 6, 20, 0]
  - [16, 1.6898265817498626, 0.6951555784928203, 0.6266033041045792, 0, 1600, 6, 6, 20.01, 0.01]
  - [17, 1.6898265817498626, 0.7276861553499604, 0.6537227753480536, 0, 1700, 7, 6, 20.04, 0.03]
  - [18, 1.6898265817498626, 0.7260315149470508, 0.624105820775464, 0, 1800, 7, 6, 20.05, 0.05]
  - [19, 1.6898265817498626, 0.7054564352172074, 0.6159380422658539, 0, 1900, 7, 6, 20.03, 0.03]
  - [20, 1.6898265817498626, 0.7568832221299167, 0.6636350844242026, 0, 2000, 6, 6, 20.11, 0.13]
  - [21, 1.6898265817498626, 0.7687120689900201, 0.6302079042245405, 0, 2100, 5, 6, 20.22, 0.18]
  - [22, 1.6898265817498626, 0.6602643085688413, 0.600685501574303, 0, 2200, 6, 6, 20.26, 0.23]
  - [23, 1.6898265817498626, 0.7798255523967618, 0.6043736908907464, 0, 2300, 7, 6, 20.22, 0.19]
  - [24, 1.6898265817498626, 0.6582276088244643, 0.6187236762499483, 0, 2400, 8, 6, 20.34, 0.3]
  - [25, 1.6898265817498626, 0.6088760206449165, 0.6083088516369058, 0, 2500, 6, 6, 20.33, 0.29]
  - [26, 1.6898265817498626, 0.6460519039366247, 0.6230662184861232, 0, 2600, 6, 6, 20.37, 0.34]
  - [27, 1.6898265817498626, 0.7736835851204847, 0.6542847011108194, 0, 2700, 7, 6, 20.27, 0.21]
  - [28, 1.6898265817498626, 0.6804155320167473, 0.5867310721652843, 0, 2800, 8, 6, 20.51, 0.38]
  - [29, 1.6898265817498626, 0.5526801489303766, 0.559643978281384, 0, 2900, 8, 6, 20.5, 0.41]
  - [30, 1.6898265817498626, 0.7665695688662663, 0.6320640690481342, 0, 3000, 10, 6, 21.07, 0.63]
  - [31, 1.6898265817498626, 0.7557645282673792, 0.620486626555953, 0, 3106, 10, 6, 20.76, 0.48]
  - [32, 1.6898265817498626, 0.7534541971486896, 0.5934081979033766, 0, 3200, 10, 6, 20.79, 0.49]
  - [33, 1.6898265817498626, 0.6920240733602122, 0.6380854782265978, 0, 3300, 10, 6, 20.61, 0.41]
  - [34, 1.6898265817498626, 0.654889669984106, 0.4726750340846948, 0, 3400, 7, 6, 20.64, 0.46]
  - [35, 1.6898265817498626, 0.734870508378952, 0.5417863865646566, 0, 3500, 7, 6, 20.51, 0.3]
  - [36, 1.6898265817498626, 0.7856947224961854, 0.5948810548179395, 0, 3600, 6, 6, 20.66, 0.4]
  - [37, 1.6898265817498626, 0.679700239215417, 0.5340862294539614, 0, 3700, 6, 6, 20.54, 0.33]
  - [38, 1.6898265817498626, 0.7310225782647649, 0.5563922450046823, 0, 3800, 8, 6, 20.54, 0.32]
  - [39, 1.6898265817498626, 0.7862181610347033, 0.5834590545444479, 0, 3900, 7, 6, 20.84, 0.47]
  - [40, 1.6898265817498626, 0.6196709278026572, 0.5288911038400649, 0, 4000, 7, 6, 20.96, 0.55]
  - [41, 1.6898265817498626, 0.5265971891922785, 0.4659114834175829, 0, 4100, 9, 6, 20.9, 0.55]
  - [42, 1.6898265817498626, 0.5864038431569505, 0.45648879367225353, 0, 4200, 11, 6, 21.09, 0.64]
  - [43, 1.6898265817498626, 0.6743626278187507, 0.5392717942606182, 0, 4300, 10, 6, 21.32, 0.71]
  - [44, 1.6898265817498626, 0.6439795235477312, 0.53978660336795, 0, 4400, 13, 6, 21.5, 0.8]
  - [45, 1.6898265817498626, 0.7031937710467094, 0.5504830601485347, 0, 4500, 12, 6, 21.46, 0.76]
  - [46, 1.6898265817498626, 0.7045503843703037, 0.5720435992424885, 0, 4600, 12, 6, 21.73, 0.9]
  - [47, 1.6898265817498626, 0.6403367662319667, 0.5743873410973095, 0, 4702, 12, 6, 21.69, 0.87]
  - [48, 1.6898265817498626, 0.7470515337305692, 0.5656156858841236, 0, 4800, 11, 6, 21.6, 0.81]
  - [49, 1.6898265817498626, 0.7620811309403169, 0.5965123455336978, 0, 4900, 11, 6, 21.56, 0.82]
  - [50, 1.6898265817498626, 0.8754352697544977, 0.601053884442275, 0, 5000, 12, 6, 21.67, 0.86]
  - [51, 1.6898265817498626, 0.8485810354159534, 0.6161661811673765, 0, 5100, 13, 6, 21.66, 0.88]
  - [52, 1.6898265817498626, 0.7294325678927531, 0.5843070252689342, 0, 5200, 12, 6, 21.64, 0.85]
  - [53, 1.6898265817498626, 0.7912786524984219, 0.5877445420354969, 0, 5302, 13, 6, 21.59, 0.86]
  - [54, 1.8443496911088832, 0.8773364581413213, 0.6223654760104091, 0, 5476, 15, 6, 21.71, 0.89]
  - [55, 1.8443496911088832, 0.7937911738395426, 0.5892443189317393, 0, 5566, 13, 6, 21.92, 1]
  - [56, 1.8443496911088832, 0.7436855699615699, 0.6151884905982234, 0, 5655, 12, 6, 21.93, 1]
  - [57, 1.8443496911088832, 0.8427386567207167, 0.6100504679676886, 0, 5758, 13, 6, 21.87, 1]
  - [58, 1.8443496911088832, 0.756647775656809, 0.5750343767165457, 0, 5845, 10, 6, 21.87, 1]
  - [59, 1.8443496911088832, 0.8054436935778345, 0.6077367710507074, 0, 5943, 14, 6, 21.93, 1]
  - [60, 1.8443496911088832, 0.7267638537064076, 0.5626581673394192, 0, 6021, 12, 6, 21.95, 1]
  - [61, 1.8443496911088832, 0.8138259640558413, 0.5462088748293389, 0, 6128, 11, 6, 21.9, 1]
  - [62, 1.8443496911088832, 0.7108536075451426, 0.5692748672626303, 0, 6236, 11, 6, 21.9, 1.01]
  - [63, 1.8443496911088832, 0.7072109640576717, 0.5394800578052825, 0, 6310, 12, 6, 22, 1]
  - [64, 1.8443496911088832, 0.8280430578259106, 0.6301326820477361, 0, 6410, 11, 6, 22, 1]
  - [65, 1.8443496911088832, 0.8028092991531679, 0.5774164800607698, 0, 6509, 13, 6, 22, 1]
  - [66, 1.8443496911088832, 0.7605387217994736, 0.5472438435651152, 0, 6600, 14, 6, 22, 1]
  - [67, 1.8443496911088832, 0.7029192769409685, 0.5713310035416304, 0, 6700, 12, 6, 22, 1]
  - [68, 1.8443496911088832, 0.6931742708385612, 0.6267555072726166, 0, 6800, 12, 6, 22, 1]
  - [69, 1.8443496911088832, 0.8326551757204211, 0.5969591250661725, 0, 6900, 13, 6, 22, 1]
  - [70, 1.8443496911088832, 0.8411321204789989, 0.589103496431129, 0, 7000, 15, 6, 22, 1]
  - [71, 1.8443496911088832, 0.7656943058779256, 0.6007891356584742, 0, 7100, 16, 6, 22, 1]
  - [72, 1.8443496911088832, 0.7209091352227577, 0.6192670507532934, 0, 7200, 19, 6, 22, 1]
  - [73, 1.8443496911088832, 0.7339357479505554, 0.6099910431689646, 0, 7300, 21, 6, 22, 1]
  - [74, 1.6898265817498626, 0.5566261645463356, 0.5009990512923749, 0, 7405, 16, 6, 22, 1]
  - [75, 1.6898265817498626, 0.6706736061750999, 0.5612145041710661, 0, 7500, 14, 6, 22, 1]
  - [76, 1.6898265817498626, 0.7519540239255411, 0.590127963466689, 0, 7605, 14, 6, 22, 1]
  - [77, 1.6898265817498626, 0.8541318636244007, 0.5944363434539915, 0, 7700, 15, 6, 22, 1]
  - [78, 1.6898265817498626, 0.7912492763178756, 0.6165223775022595, 0, 7800, 14, 6, 22, 1]
  - [79, 1.6898265817498626, 0.8189073027043657, 0.6535766051938303, 0, 7900, 14, 6, 22, 1]
  - [80, 1.6898265817498626, 0.7855483170666208, 0.6011731214504218, 0, 8000, 15, 6, 22, 1]
  - [81, 1.6898265817498626, 0.6876467519376185, 0.5361745969640387, 0, 8100, 16, 6, 22.02, 1.01]
  - [82, 1.6898265817498626, 0.8163596383826308, 0.5919135727236063, 0, 8200, 14, 6, 22, 1]
  - [83, 1.6898265817498626, 0.6677883147828061, 0.5642905578099423, 0, 8300, 15, 6, 22, 1]
  - [84, 1.6898265817498626, 0.7504504822562353, 0.5788383409752927, 0, 8400, 10, 6, 22, 1]
  - [85, 1.6898265817498626, 0.7152439047412017, 0.553933311748846, 0, 8500, 9, 6, 22, 1]
  - [86, 1.6898265817498626, 0.7540153743964795, 0.5517334110058233, 0, 8600, 11, 6, 22, 1]
  - [87, 1.6898265817498626, 0.8292758603950874, 0.5606344368235108, 0, 8700, 9, 6, 22, 1]
  - [88, 1.6898265817498626, 0.7357035106689749, 0.5395241589216505, 0, 8800, 12, 6, 22, 1]
  - [89, 1.6898265817498626, 0.6211274981176956, 0.5030482304837464, 0, 8900, 11, 6, 22, 1]
  - [90, 1.6898265817498626, 0.6641902383618511, 0.5137125978712088, 0, 9000, 11, 6, 22, 1]
  - [91, 1.6898265817498626, 0.7034942777700113, 0.5978033333745437, 0, 9100, 11, 6, 22, 1]
  - [92, 1.6898265817498626, 0.7562920068230192, 0.548244000730511, 0, 9200, 12, 6, 22, 1]
  - [93, 1.6898265817498626, 0.5966576919074157, 0.5209342685646279, 0, 9300, 16, 6, 22, 1]
  - [94, 1.6898265817498626, 0.7210349122346968, 0.5503407551886457, 0, 9400, 14, 6, 22, 1]
  - [95, 1.6898265817498626, 0.6889505720556335, 0.5606653077538811, 0, 9500, 12, 6, 22, 1]
  - [96, 1.6898265817498626, 0.7105930621368297, 0.5095628031016947, 0, 9600, 14, 6, 22, 1]
  - [97, 1.6898265817498626, 0.6791392017125694, 0.523913292484528, 0, 9700, 15, 6, 22, 1]
  - [98, 1.6898265817498626, 0.687995734056835, 0.5184236909431504, 0, 9800, 14, 6, 22, 1]
  - [99, 1.6898265817498626, 0.7354226293578796, 0.5868850676313182, 0, 9900, 14, 6, 22, 1]
# checksum 3012c943dc23e10e
