taugait_checkpoint: 1
generation: 78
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

rng: 12461648942210522817 12541669111437222106 10910012419995762675 2597456267485721165 2244199684008839221 10791654348006334695 8050585666303296528 13104934268889658079 16422548989509832623 15328461429709762673 18160538114605690536 7652826472720278375 3079530265713781012 10735573230757637913 8975505124624174833 14052279197467140743 6268245758064332655 11693285308748360748 13073162505550901711 5949129835884621432 17838101201207661990 11696875079029405236 8343589286944561293 9921699536018494659 7027537152308422083 3556981375397106293 15082327604386362912 1976602162093879384 5963376348271211738 17938994740241280657 6397071982495258483 11744511572792822704 14375805015689129421 11346128382431402603 5326276431281595378 124771763574860806 13567118059479705062 13661262559135685071 15188348803015497668 14345753789934826955 2703878547979987306 14456093235018303726 3017822405485823481 655322271098018725 16266952387959848282 5252021845286001654 3619566357107690559 1858587360256999323 7457727040369807413 6246449283210548085 18251407261633613848 17758934192022006328 8420462565331492732 525146320415669466 13087103795520030125 12662749766827048235 3671591263863140721 4442361080894025076 5371710255739269091 10493573142025695069 6192408740956866942 14040484416927078462 12645802612902202714 12341081189859999523 9215564639410555213 12644769205873586030 17108539145022620314 15577820252837565733 12249906706822639278 17374399601723048561 9821354055385767732 106925531840217400 14442956632633138476 1940942542388844241 5198770635843039291 12388195542359937004 7613118801692531519 7002696578345173269 5652326332617910990 16045160707841022411 10800643969177552796 5831780917021362656 15176181651791240216 13321439599766663966 17743890727312611958 3940007478830155168 2766590361040212500 591963875605053414 11567320877820815986 15410168066909847184 12902046491174557449 17500884936628043148 9734055062694968740 15312883248418553936 12327132929295398513 7629253573592452591 7517427285957076585 13682767095367023773 2040834068040674625 14399266843801539535 913132024540152405 12306483182106358909 11683660444768931033 4689726027527473831 15164154096634317096 1650162588631167351 1224836858729551454 2224582026498325718 12084246220400779699 486385789669377064 6681852704171171224 11377316047283168207 13774898065250188558 3551470764009127226 126663063092529354 9551418627762952576 5579474351889834358 6319640543035784657 4470429929208357974 7320766374122082120 9356697956268093513 12627615264096937887 7111781146770719359 4199959338513672889 318520439082717854 3820067596920313731 6630296719964858425 10336272788088299238 6441101541346266135 13444937730927885270 12096922194635151471 3143064481243707747 14134486615796758878 8086796860255088613 4137252704423123537 3173806782953439641 933978591614793607 4115037518065702481 5849648019792412934 17205119042348106014 11324607292822332897 2563588332055681867 11812148586328800468 1685525656640019704 5114747659137625658 8091905543703881251 9563596928274353380 8500206618510412068 13545622043071571620 13638230707178921741 1346833885437787533 16628758053866468068 699058691708095779 569000332648053061 13530331719563468818 5086529827641259807 4194396819014877187 10526166540278863575 13465704823119661503 4874856920512576002 1897199107782201405 17821912104388918631 4441881514456058020 8155691045113945654 3509690578467879324 15320611567155617787 12130267511224427017 13412254717554073073 8053917703860107254 9724518314987610438 252501046590571455 6472052064207251049 5485453531883257548 1153210416679095496 5558565010424968847 14832993260867214704 1007897939005554123 1300882250654965652 5701289658993098433 9220903156993118488 10580347728516834622 10295916898395070153 16162313150412025681 17283214486474780110 14039159175715431809 4824786436655248813 11644215100412531235 6894655601563532601 317711368890054206 11510469108360536839 12922949782121963660 8720134695533763299 1356579808278596266 7853839817154245014 13246555886962589187 5670097478773112665 13329189582639322053 14027670224002438730 7373632066656306479 11290574040344754347 3882176543331451216 8850896513065962744 5520178448481151030 6234519303335593743 14893509167876766366 2524400329162785357 7151334885619451157 16619159715173421444 5836455352527365366 98103203821994250 12368495450910569420 9114314993196139559 593692712834054860 11295249805441474432 8739010784002159597 10718768367777875134 13168622752362231881 14639688833368895898 10962003536999190852 9506896596146100487 12815481653326702979 9511224426295046490 8453096856597719499 2068101747358638265 2885552752996610925 17991470262494632815 16623497492681481873 10815896959323747167 12702164146718842182 4420118758095869141 9531363951320235233 10442250076954455966 1532225545194897950 6812122165054296382 14069451566524393010 4596392449001821275 5399185111676914652 17070152853069878574 1262390865717475762 15159359683083979068 15151914826690311777 7197568118911079691 13091441913031778149 3814604872682859158 5861220474508111030 3152273978962382691 17732611780287794907 14824197866754811558 16596592844781407000 435022717765914042 8082905764671582290 6134834089981992285 5274413524387380058 8725993578744712625 1147374401211349279 11015374568982180581 14650066767053657920 7603223616287752612 15520800722571627394 14045016098243446807 14604696942914578746 7543862069194759163 11306346730999483871 4066788572301523331 18356324845110479763 4080025598643147394 3720552995231302853 8152851892102095917 7345900992292097034 9146285699319177381 4954499709381530457 14327361337653269694 14059598814936072754 16140540510842880969 9145929915070591893 827798008571164008 3365810008897389393 12170822085163342933 6880191268837599572 16941327153137500221 11820404325886440638 5089540105385155809 9741125388497305320 7980970497309758613 13422406882014354170 17738320763490831969 4634121729710744035 3691638322629427425 4226178136691385905 11110891182538562692 11803720895338766031 6010728404133290056 4260188994878904803 17357553417534433060 3239617113954194891 14533742657096406513 4805074424351598677 12665966959012515269 15960345691747987979 3993135790999536600 16150097994165848212 1082052467040520748 12316427659578838275 12491347638536240569 8410168533563882918 17538737311333746851 15059428557988364415 2395864551248090586 6727329516881087110 8554063489425539945 14387382187929181827 11806631880123490710 224
next_genome_id: 7900
next_species_id: 142
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 6, 23], [11, 7, 25]]
  splits: [[1, 6, 10], [3, 7, 11], [4, 6, 9]]
genomes:
  - id: 7800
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
  - id: 7801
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
      - {id: 7, kind: output, activation: gaussian}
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
      - {innovation: 9, source: 4, target: 6, weight: -0.2128726133921699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1154848902350043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9440616704796676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12451892468368317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7270556213569349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21586731578005125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7802
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7256554677875302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1367816482883693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.819076303374608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.079312970480463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27693626084144074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1081072100484506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02178492121347686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.017677184983311056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42648012298362104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2553030664016906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.24433428103874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4281123006344798, enabled: true}
  - id: 7803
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
      - {innovation: 1, source: 1, target: 5, weight: 3.2358567150438606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.156396970319951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3195600723538259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.201843736639644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27397046359795985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0392206781175337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633633209766644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.091150681158032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8243670471576354, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3245655957433602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.102347942198632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4573208166182705, enabled: true}
  - id: 7804
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.263786693191719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16135622831500804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9754789553273873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10452079518847612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4338049861894641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.586538549018036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5978057286014495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.746049671394134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.864550034350457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25801977991304414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04701073099278219, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21900855669394695, enabled: true}
  - id: 7805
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
      - {innovation: 2, source: 2, target: 5, weight: -0.6230487372247844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.104695534908552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.21532719219247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.64438699549903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46908769779559556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.48766831759227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5003866340775935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19531235186453316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7806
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
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7256554677875302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.309057356979392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.154307955612772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0447850385900423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47814908410890516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9652527064728047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.009434978621043338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6978836277621174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5490726773511811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.707576973233434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7807
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6679716005197416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9833142859241573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7256554677875302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2361972894563467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9035284877200409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2716567301509738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7501919448666838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4399840838694038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3841014411576356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.017677184983311056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5578928853283267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2750738900952131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7808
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
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32830023121379454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.359527915904927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1509035396460465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0413604356474397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8557655901794221, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5275448471256636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.017677184983311056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12541412633031634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9565351093914456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3475249280078627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7048304975843136, enabled: true}
  - id: 7809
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
      - {innovation: 6, source: 1, target: 6, weight: 1.4679491441251196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7078598078981071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3741979811216096, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21948531160702517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4149708173878133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1881102175641932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0110988597711446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7029138915709074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7810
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
      - {innovation: 5, source: 0, target: 6, weight: 4.071818344891085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114095813401463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2646865713007547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21835343975346166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2507060649940499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3045614000730743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16708650011575654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.899918918468706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10360095973071604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5578928853283267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48720998960814316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7272732817122709, enabled: true}
  - id: 7811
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3195600723538259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.64438699549903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4822511553400857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05514845139563501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.537502367518675, enabled: true}
  - id: 7812
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8067498168057974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.469027132864838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3065726601857979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7631908911765795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114095813401463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23219077021101397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4549607967927705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2507060649940499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.72687668405984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4651647420122371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23958105024480164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5642141716352063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48720998960814316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5271744335735582, enabled: true}
  - id: 7813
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
      - {innovation: 2, source: 2, target: 5, weight: 0.8682174476383235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114095813401463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9052044549930683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8792888293495208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.384901153101773, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23958105024480164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2916032894773172, enabled: true}
  - id: 7814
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.009671833352361547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.438916859948256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.21532719219247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.64438699549903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31801211053603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4830262880949894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.48766831759227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5003866340775935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9565351093914456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2308696958591938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7815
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
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2274006798729441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38141090791035304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.21532719219247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4805289465455391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3841014411576356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26688785036668816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.882768130428538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.078360413352143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06832739297319285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5621381267382684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.291352532142674, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7816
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34330274129810845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5063784176989246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5282219571451123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.349807747200846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8913342356672108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7741591826190348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7076052196787885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.116515056830618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6833155162352256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6332837232704271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11577700007400782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35442038973054335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0210552777332673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7817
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.469027132864838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06027980487759321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6956625565139842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.079312970480463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4363089193855393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.248476447078994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11692088336417036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.406833539551215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7120424062133166, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.511465810983196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2553030664016906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2750738900952131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5271744335735582, enabled: true}
  - id: 7818
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7773784972088843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38141090791035304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.7631908911765795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114095813401463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.64438699549903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4549607967927705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43255657873210196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4075067686500005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2100054971210697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08146818330059796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5578928853283267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48720998960814316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7819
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2017558072429413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1091723954090007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01161606433175516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38141090791035304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.21532719219247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06514901075755991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.59631159561471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.48766831759227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.380930345246126, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.296211218019351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5666712160696677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5745399613665603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49518111354046435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7820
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
      - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8157026008125615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31171053971221174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9502094061225073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.079312970480463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6833235415295545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4549607967927705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2507060649940499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.72687668405984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.746565624324238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04276132681183653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5578928853283267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2750738900952131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2179608711483027, enabled: true}
  - id: 7821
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
      - {innovation: 1, source: 1, target: 5, weight: 3.263480395053648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7256554677875302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2385256274091736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.796710750019881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5824115932855047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2716567301509738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.221486306485919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1081072100484506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3841014411576356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.017677184983311056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.064964568922819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12541412633031634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8361909072488252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948280911686048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8210018187166217, enabled: true}
  - id: 7822
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1150813125479193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7256554677875302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1010846794005027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8403223735263254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2716567301509738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.221486306485919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5660038644968652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.906165443952065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.017677184983311056, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6461875408597773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8224330309329494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05155860822819197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6773250068661691, enabled: true}
  - id: 7823
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2646858139267807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23133024892891102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8456634968750367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3013068219484345, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7497784094719873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33032159928445504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8307975203030737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9200763993709836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.572883614613427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3482718023683793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9565351093914456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16744893753626233, enabled: true}
  - id: 7824
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5873802901929441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8682174476383235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2583628423484898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38141090791035304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.114932072059627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.114095813401463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2646865713007547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.71300486751899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2324390599408557, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06785204651149396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.736321925534605, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23958105024480164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48720998960814316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5271744335735582, enabled: true}
  - id: 7825
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.97093777080094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3748357989452165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.985824503146154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38141090791035304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.21532719219247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.02814050598699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4213365857342233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7076052196787885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.48766831759227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.320926650391568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.240173135165005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5003866340775935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9565351093914456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0552909414588239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1724956138587819, enabled: true}
  - id: 7826
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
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
      - {innovation: 8, source: 3, target: 6, weight: 1.2022366155819173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1081072100484506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02178492121347686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3841014411576356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2122034967533539, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9974812327913432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6004923776692035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5578928853283267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2750738900952131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4281123006344798, enabled: true}
  - id: 7827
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
      - {innovation: 3, source: 3, target: 5, weight: 2.18688116446838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38141090791035304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.21532719219247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.64438699549903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7147939788184388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31043022860202063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5760294320989954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7166810582948351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5544369964209799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0926243575761112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05514845139563501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 7828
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
      - {innovation: 0, source: 0, target: 5, weight: 1.0594333229090247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8157026008125615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8640738243066686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8100065664317986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.079312970480463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3154923317704077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4399840838694038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.430004346418164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8953421995385282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.529448017063654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.385633374881274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23958105024480164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2553030664016906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7144383770287933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5271744335735582, enabled: true}
  - id: 7829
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.756387848935959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09920742580612206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3195600723538259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.100745081989202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5656868469360146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2832374517418208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27653351821592054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.900856758359484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16465417175907618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5487999887788577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.00015912839984125182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47423727057171866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.322623837414313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8887801408517138, enabled: true}
  - id: 7830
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
  - id: 7831
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.301390776315298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8760027563607111, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.689021773863651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6936078502150909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0005243631184791431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7674378217601963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3377943273686432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7448459676388466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2781299969319107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7654743932090274, enabled: true}
  - id: 7832
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.153529129958481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4012398923520157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0579325721713695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0981403163576822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7919401113499147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.89067331813823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7728089105429066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.756666982486374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0356875017030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.990239913307709, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43650223421406587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5374254224696601, enabled: true}
  - id: 7833
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1990534924522667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6723227132689114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4304692780483033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7919401113499147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.89067331813823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08735388496808083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37568616786435594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3377943273686432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5481261436552887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19138274047203738, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1141879766103093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3508022941209905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7834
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
      - {innovation: 1, source: 1, target: 5, weight: 3.5860421678763403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7443761518886642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.009099544642977839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6052773576057207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9064619209603682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.846246390944107, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8438233707632283, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.186695586692227, enabled: true}
  - id: 7835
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
      - {innovation: 1, source: 1, target: 5, weight: 3.298726031524336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6158025986865563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8178627297691676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3001538294177032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7919401113499147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9790714798593022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.855816120535052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12575505922151534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8884748419864245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.046464386911908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7836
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
      - {innovation: 1, source: 1, target: 5, weight: 3.7847415127790556, enabled: true}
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
      - {innovation: 18, source: 3, target: 8, weight: -0.18776322809651355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7654743932090274, enabled: true}
  - id: 7837
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8296666853264965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.979003254108877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8240249039875254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5184871308997966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7945373421900876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13014218639392047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7838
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
      - {innovation: 3, source: 3, target: 5, weight: 1.6134972215431878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03057961028259476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4818073913084366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17816788285372165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0029072277522006473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8971719796085111, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3186334533377193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8515526284478878, enabled: true}
  - id: 7839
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
      - {innovation: 2, source: 2, target: 5, weight: 2.2413039835866133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3001538294177032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7919401113499147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.844780297979089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7153574571537404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7262744512497178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4620602281734294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0356875017030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.855816120535052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8612044685308573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.446662147636132, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5713557219057115, enabled: true}
  - id: 7840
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
      - {innovation: 4, source: 4, target: 5, weight: 0.7032035753226253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6936078502150909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0711074955884028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9513428474643448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3377943273686432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26316735618274234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1141879766103093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8801019554196552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8920235991687515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7826931181447536, enabled: true}
  - id: 7841
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3647277416524497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6723227132689114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.550613217103874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3393085271260772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08735388496808083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7674378217601963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48766522831216363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9819403757664564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14595900700750836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.553292603287074, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1141879766103093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8276695187666689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9651815443176952, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7654743932090274, enabled: true}
  - id: 7842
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
      - {innovation: 2, source: 2, target: 5, weight: 3.05460570365291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.037715921602139615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04781746638641837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6794918789628754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8229325422400646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9030616224433103, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7843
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
      - {innovation: 3, source: 3, target: 5, weight: 1.1624916681964437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03057961028259476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2187733502610554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.871971634936502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8710193277495275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.280744070565433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39873341933638073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.221214838625746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7844
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7386504929392014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.354632061281338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6723227132689114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.443358621820272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01519929180288175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7674378217601963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3377943273686432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2779833012306494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14633483255609203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.41148418112526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6868337006326604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9449216961360198, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05343907194572328, enabled: true}
  - id: 7845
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5527609380758185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1990534924522667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2431752992295544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.417861145567447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08735388496808083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7674378217601963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5892944991689417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.055043030943956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4485542695215511, enabled: true}
  - id: 7846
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9713500858897148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4012398923520157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0579325721713695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6167189561177238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3001538294177032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7060048853091841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.529982450211647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7957630673242072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.756666982486374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.020580020841226343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.855816120535052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3619530728142025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.678315060179039, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5697566547723087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7847
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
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
      - {innovation: 4, source: 4, target: 5, weight: 0.32846004054775924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6936078502150909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08735388496808083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9790714798593022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34637026481332645, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.855816120535052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26316735618274234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6039839626575962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0289163073076515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6893759060819408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7848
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
      - {innovation: 10, source: 0, target: 7, weight: 0.8143622449167685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7896924571757868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4328197598706316, enabled: true}
  - id: 7849
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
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
      - {innovation: 3, source: 3, target: 5, weight: 1.787023004991403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03057961028259476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8681465053166857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9876710512299449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8551534317178962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.151332063693934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08249249324905339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1463558137216259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32452306045531, enabled: true}
  - id: 7850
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
      - {innovation: 0, source: 0, target: 5, weight: 2.152184075101436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4012398923520157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0579325721713695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5707125207491361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1626873908974561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7919401113499147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.35055676675278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635273352934166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9790714798593022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.756666982486374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0356875017030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.855816120535052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7774137144263144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8559182937741863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3456925337673271, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09582089962333978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3557195905268178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14633455180224592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06856874293241433, enabled: true}
  - id: 7851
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
  - id: 7852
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5212571380257782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8923515471267054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9553897858633835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6185172188241659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6858332895946102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3317383270148062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4104344811925675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3347630596299727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4902975245056391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6518734511850073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6905377686160521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5329590825817905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3390464471455407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7853
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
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
      - {innovation: 12, source: 2, target: 7, weight: -0.6803068234478649, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0189535454995224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.591594321693929, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27777104795580754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3855592883650551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7854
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6604689062099263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8821751030220852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26952861839677733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.981075767313335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7842086340747582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31702111521264875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1445996256826767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5565009388448543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5086999910057142, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8495425149136144, enabled: true}
  - id: 7855
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3090914208956684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0432946510032624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47614841338961944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9246978500887278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9747768761033929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10230301313158197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1002554455192735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5422869127952168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5073914446755972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43854809559392527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3983109677878074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7441856876484745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.702813291760125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4599550000320837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03156996764990361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9328356997346169, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.574230973699264, enabled: true}
  - id: 7856
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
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
      - {innovation: 4, source: 4, target: 5, weight: -0.30684084290564484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9747768761033929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0524206684603006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0215635785455204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6848532623293913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0398443087275298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4628571644495096, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.702813291760125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8416876565044874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6241596774431762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.574230973699264, enabled: true}
  - id: 7857
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6850366341244363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0112997298795996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00037540846412881246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.00928448913116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5956935598111771, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8635888024942866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8591872436213333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9019905886427942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4167635570962267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7858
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
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18301396917812918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9768583322732836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0434914205943018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5831570333711149, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3855592883650551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7859
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9912420993903674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13246662035879414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4839656715234493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4285541803320956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5938560754139981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1252124156280472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5247884333295159, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8245390256898593, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1566876600136649, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2670490272407645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9019905886427942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41430410277972846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32379085341611, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7860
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
      - {innovation: 2, source: 2, target: 5, weight: 0.479906488026536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28588947995671987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18301396917812918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.090810856547964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06624456174220494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.31992662154725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9804133174682779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.293437438217681, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6987701303670288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7861
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7018044604733011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47614841338961944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.146122050079315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12412503278953313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9747768761033929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7160106199172076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5335895570473157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836638342075378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6071077569055195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9149559703416317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3442860357158457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5520161880160994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4599550000320837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03156996764990361, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.574230973699264, enabled: true}
  - id: 7862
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
      - {innovation: 5, source: 0, target: 6, weight: 0.18301396917812918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6858332895946102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7185759635684306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.200237477307181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.527868268648732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18304985307677923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4344933695394576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6246397939733663, enabled: true}
  - id: 7863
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
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6588982564044462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3770066115218029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.700338894904113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38928509208418105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1962010203998177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.87932246522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8580145275266209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3855592883650551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7864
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
      - {innovation: 3, source: 3, target: 5, weight: 0.526285507069971, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1183910844822797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.00928448913116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2934835719635446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.183466914537202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6848532623293913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.4084934968321066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8416876565044874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7865
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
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
      - {innovation: 6, source: 1, target: 6, weight: -0.9868418639108207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6858332895946102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8382998484359026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4934929162371205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05198211058781754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6682380147182752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.053197053166583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18304985307677923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3390464471455407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.513071677346093, enabled: true}
  - id: 7866
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3123290340648693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9890519342653596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18301396917812918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12636343439639097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37503202101726996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8238246512863443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.172621851782374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8068318566755995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04119860636844619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7867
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
      - {innovation: 0, source: 0, target: 5, weight: -0.17838473503229807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5164894715385451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0835029966242666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8780523201196471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8742174661891624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6975284021281372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9825848675919688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.645981871316975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5086999910057142, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8495425149136144, enabled: true}
  - id: 7868
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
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
      - {innovation: 3, source: 3, target: 5, weight: 0.3116992124647051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07829471354140222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6858332895946102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7842086340747582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2720568969973687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1014950086645823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6682380147182752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5576848623876345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.418173198426313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18304985307677923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7329117067771593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.58887094193957, enabled: true}
  - id: 7869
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
      - {innovation: 0, source: 0, target: 5, weight: -0.305065054951325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6477516819455358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09047405867437708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34746267202956826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38958607381461174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8960860667590488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6123222049195883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7802156009755439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.181600527000897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2698933558047085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4366966829008607, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9143398463750446, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5086999910057142, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136200617859467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9675451479099113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.12422290439695, enabled: true}
  - id: 7870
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
      - {innovation: 6, source: 1, target: 6, weight: -0.3548559782882873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.981075767313335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.125246060410743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.377388064725553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4378978415776085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27381736358001985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7202217382926797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6518734511850073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5328245962517546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37446031381442413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15576231930775536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18483331780371004, enabled: true}
  - id: 7871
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5212571380257782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.847573396343059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770807429811146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.241724327660137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3057072776143396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4623990902744036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07829471354140222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6858332895946102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3317383270148062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7815442294965012, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3282110644411107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.825089670957201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9360431719121118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2283820216274237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2157134841130549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0407200592967554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9019905886427942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21695437498628478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3855592883650551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.710882094160707, enabled: true}
  - id: 7872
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
  - id: 7873
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14487101637885547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.544784195541018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6340430566894453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.144315283133593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8779453286497159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0870208842769795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0219449347299676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.016768470642574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9873907096479124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.686980650793287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47336299618893496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1620748358676471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07446010280940583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7874
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8794197883737899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9653872804063033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02915063094363465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.028698384262427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3195600723538259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48896948511526583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.368054855317146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5355294242828348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.119794431387196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5666712160696677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49518111354046435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2583969494099472, enabled: true}
  - id: 7875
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7480306672688388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.544784195541018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34433823986194884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.144315283133593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0870208842769795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3394788278249033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0219449347299676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6295431303644579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8567297079719616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8580987503788133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3514187606883388, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5369607595816147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4064822431366413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5675967179945389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7876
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.544784195541018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6340430566894453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.049850983095713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0870208842769795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5590650777304896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2965515509455106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8717379255311026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3261062117759304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.838211304178981, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13267929136212314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1620748358676471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13967702383027508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7877
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01938633673911827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6340430566894453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.144315283133593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33111553166900737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0870208842769795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9525908998532151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0219449347299676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6295431303644579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8567297079719616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.838211304178981, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1620748358676471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29557338469362365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7878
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.544784195541018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.144315283133593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0870208842769795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0219449347299676, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6295431303644579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8780647718313537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2568287093712045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1620748358676471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7879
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
      - {innovation: 4, source: 4, target: 5, weight: -0.4389014296832229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.229613974698529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7870216902009788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.129070207123461, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20475498877839804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5216100690112024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.886982531136939, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5217050476892093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49518111354046435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40082030039785665, enabled: true}
  - id: 7880
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3636852639553709, enabled: true}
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
      - {innovation: 11, source: 1, target: 7, weight: 2.934118726018122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0008795438690976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.838211304178981, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3267698027984701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1620748358676471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16211597211482032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7881
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9649224274778673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43486617245817705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6493687745550409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.144315283133593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3195600723538259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.0870208842769795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1770506947160815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.041495502964960906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8592663732083277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.129070207123461, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8567297079719616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7299897780742863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.119794431387196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38342368403731597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13967702383027508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 7882
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9725738095513203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6984902871073797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08960103901550209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6040821301956274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1645736719097424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20301621770637274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.516877461617257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7883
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
      - {innovation: 6, source: 1, target: 6, weight: -1.4080051427351745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14313226150796166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9744184763824703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7884
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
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
      - {innovation: 2, source: 2, target: 5, weight: -0.17789802146862166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8137092274836342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6495159041576173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8070939217755737, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2733881064943462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04083034944050443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7885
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
      - {innovation: 3, source: 3, target: 5, weight: 2.3126653096426466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4979123549915303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19850835904235659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7893568491619675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.215872001149916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2867217857221758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0989408653129633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4586373639960011, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7886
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
      - {innovation: 3, source: 3, target: 5, weight: 1.2977878622524557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09383529792826942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.169562041738543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3958585240697319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.036129313779978196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7887
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.025970795559856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.076944156391701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49580190495789356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6210509440714842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9061945996557177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.042044741189896095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4972421908214093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7888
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
      - {innovation: 0, source: 0, target: 5, weight: 1.3613169904526137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.264886067989609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49580190495789356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24054861933390762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21878781074959783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6651531386582675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7624532473456074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.38066875822519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4438016889757873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3616216041322037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7889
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
      - {innovation: 1, source: 1, target: 5, weight: 3.4850691771435165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49580190495789356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13730541725436352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.230067732826386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8943379781281732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07692514645393167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1885775703829973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7890
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9281556842524052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6984902871073797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49580190495789356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6121964656664314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4621587389646271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9190606894630452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8085857035381396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9580240497725538, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.323584497812366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7891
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
      - {innovation: 0, source: 0, target: 5, weight: 1.538632220971756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6984902871073797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49580190495789356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43512889903725555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11976506362560801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.725736656705291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5808778365680544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.387758947449524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11744218623412639, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.775542382316718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4811992856620927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9632089176070628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7892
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
      - {innovation: 3, source: 3, target: 5, weight: -0.6897802381379021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10204278927833091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.081664226430156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43190070982996553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5558041528046735, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7893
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
      - {innovation: 1, source: 1, target: 5, weight: 3.8999833088164144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49580190495789356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.037157018922115675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5517384038588516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3059340148865398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.976639101402825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07624288874878937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7894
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
      - {innovation: 1, source: 1, target: 5, weight: 4.157157050855627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49580190495789356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5567093404727229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5153865329972454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.115147628554541, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8251009322735112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1877495165234535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7895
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
      - {innovation: 8, source: 3, target: 6, weight: -0.3057720801691488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.19161413483486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48214231008562836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7896
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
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
      - {innovation: 7, source: 2, target: 6, weight: -0.61121357090435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6468685222249537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3188900648094077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7371650777208885, enabled: true}
  - id: 7897
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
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
      - {innovation: 2, source: 2, target: 5, weight: -0.41424395310093753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.483805283439537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8377866719028286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7046975478412365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2000490218924704, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36785063919068545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7898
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
      - {innovation: 1, source: 1, target: 5, weight: 3.6984902871073797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7406936066216456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6272557446839104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26964250834905024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06255456419362537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8476572363225123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.844906281441628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17678295067774286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.934647605238262, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0487720792867048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5733429456078678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.108501287146856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002138104032465532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.522927370069723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
  - id: 7899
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
      - {innovation: 7, source: 2, target: 6, weight: -0.24249236874748326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3746089349048677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7467586906153981, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4004072394731779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.045619573500074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8332980370998022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.183954296499538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6622039242786049, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6793843588410844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0406810275952385, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6344721142827988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4490141370708063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5695121538830896, enabled: true}
species:
  - id: 63
    best_fitness: 10
    last_improved: 39
    created: 38
    members: [7800, 7801, 7805, 7806, 7809, 7811, 7813, 7814, 7816, 7818, 7824, 7825, 7827]
    representative:
      id: 7726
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
  - id: 97
    best_fitness: 10
    last_improved: 58
    created: 56
    members: [7882, 7883, 7884, 7885, 7886, 7887, 7888, 7889, 7890, 7891, 7892, 7893, 7894, 7895, 7896, 7897, 7898, 7899]
    representative:
      id: 7797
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
  - id: 105
    best_fitness: 10
    last_improved: 65
    created: 60
    members: [7830, 7831, 7832, 7833, 7834, 7835, 7836, 7837, 7838, 7839, 7840, 7842, 7843, 7844, 7845, 7846, 7847, 7848, 7849, 7850]
    representative:
      id: 7740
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
  - id: 116
    best_fitness: 10
    last_improved: 67
    created: 65
    members: [7851, 7852, 7853, 7854, 7855, 7856, 7857, 7858, 7859, 7860, 7861, 7862, 7863, 7864, 7865, 7866, 7867, 7868, 7869, 7870, 7871]
    representative:
      id: 7761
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
  - id: 127
    best_fitness: 10
    last_improved: 72
    created: 71
    members: [7803, 7804, 7808, 7810, 7812, 7815, 7817, 7819, 7821, 7822, 7826, 7828, 7829, 7872, 7873, 7874, 7875, 7876, 7877, 7878, 7879, 7880, 7881]
    representative:
      id: 7777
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
  - id: 138
    best_fitness: 0
    last_improved: 77
    created: 77
    members: [7820]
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
  - id: 139
    best_fitness: 0
    last_improved: 78
    created: 78
    members: [7802, 7823]
    representative:
      id: 7802
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1718715080686946, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.424206446579115, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7256554677875302, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1367816482883693, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02344986969094595, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.819076303374608, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.079312970480463, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.27693626084144074, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1081072100484506, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.02178492121347686, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.8622614668214563, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.017677184983311056, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.42648012298362104, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.38942705187903737, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2553030664016906, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.24433428103874, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4281123006344798, enabled: true}
  - id: 140
    best_fitness: 0
    last_improved: 78
    created: 78
    members: [7807]
    representative:
      id: 7807
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6679716005197416, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9833142859241573, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7256554677875302, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.2361972894563467, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9035284877200409, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.459483778493575, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2716567301509738, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7501919448666838, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4399840838694038, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0667729641584527, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.3841014411576356, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.017677184983311056, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5656641145020567, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.882589501999943, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9908461897804379, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3670173855920928, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5578928853283267, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2750738900952131, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.008073648483889029, enabled: true}
  - id: 141
    best_fitness: 0
    last_improved: 78
    created: 78
    members: [7841]
    representative:
      id: 7841
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8218081794506016, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3647277416524497, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.6723227132689114, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.550613217103874, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5406319399615505, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3393085271260772, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -5.1453782268252715, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.08735388496808083, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7674378217601963, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.48766522831216363, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5571077427055484, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.9819403757664564, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.14595900700750836, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.553292603287074, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8343779445892514, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1141879766103093, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8276695187666689, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9651815443176952, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3527264295248638, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7654743932090274, enabled: true}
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
  - [77, 10, 2.320962562760921, 3.6336170493731554, 0, 7700, 9, 6, 20, 0]
# checksum fnv1a64 b118f39281485b68
