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

rng: 6077877507211732498 9219398039749919974 12366137827769163827 6794932855135514464 11543950242678157195 3406494340300500925 16696082523166109240 17424076063182052469 3324295267083966823 17231045804220955668 3573332798550506171 2891510185652737489 3949884794320580795 8512588547762409228 8833391052198022678 13146151888359134836 14739251816579626311 5375307493445541203 16798106217882415308 10689326126331156638 17341516689360737534 6902974332553948555 5946889586537788331 13012199827579404776 15513971401392224226 5486657404810445353 1716845191954512357 1110008128976597521 10503788162693327054 9822348628424613173 17513971522192540853 262518813267153089 18201755530932533240 6684358140588386870 18126693229652741330 8400703674992647777 14649869627669343855 11089596791254871694 15233583608339088561 9376235836961915908 4113314761922006018 9422139083784022854 8313681580854902763 4630678849044023822 11941101192443924628 10457497986988171439 11589609504899664097 16143804656917119396 5019505570308845370 8161801988915875484 10468241520618099199 8299362898855934400 7164375012777341144 10462385497918312209 17863420934525754271 6891855130874762377 16992260364050700268 18266856519270340186 16097414295208923405 6425786220928534485 259507993745345039 12365780324639319798 6885420245457009583 14598592726620386307 782766550163304012 4686885264949731412 6528635014592584325 9460451177229675587 13126264079351902028 16376207838917211904 3613889929731197574 15444763765463937206 15936087366966277598 4582753184985726901 1136456893833422545 16724122719156768365 3640337047212834947 10372802946089038979 14230679949762833333 14289061533266094146 7894855374023561830 17337952052817312681 755872965715398320 6876697364436571908 11824825663415844586 9584376197298941353 3422400565734725930 16530528139734953141 4930891198060833048 13770705047205013958 9942994425043431434 12906870211231155173 16561181017383001970 3896060744645654038 7293442792070460191 12304294225064828810 9103975870155587548 373466167636799949 7951879453677513706 14812938093975462380 10773336483090835448 9888619486078065440 9854103739361761560 324429007198552954 16536187666129855232 2949316265056942859 7931711316036542794 5499152996460556354 7787910115188033515 15143678858971717203 10435684003844261310 11045328368948750989 7378227193950556357 13919021964385235718 2922537599511398683 2591998801353001984 9255344079782519186 8233896541026797851 15696582242780267702 13165214589494902151 7226523932568970263 2956471158824217846 13815959229359219549 9240917588264156946 14673915060828542472 4158247791990188643 1775785222753948021 3542606642263637421 6046131288655650581 2687047412993895365 8131923819410248877 10599577859738009238 4785490995781441913 13454349098828726796 18028200378895857048 9450169601918915545 3947293042620890832 1274834257101686878 16581727870644952023 12472818540657747383 196516602690660969 6906122180671589978 18389000898227213571 14433151040583826361 3344499978093469367 14556238672037943361 16512689921984071962 7020396790645509481 1612941631044449003 1693944852244585990 2369338967499993722 17280593834009207667 3524621964990884476 13347894167771266515 6868947107533929478 9723556062747058885 13265448619548032923 11413842813762569260 6592320336847531355 2087700307489610209 16072536911068734401 4433005690024365057 9012407154139140231 1357226894943905762 506984558346400988 10381691664508521785 6008015380431904627 17230570700945649562 12002501579101887238 1475753811735244287 17116126876599872906 13008997083445325147 1205005425038614904 17955807811587472454 10173148402996798708 1972246505677645901 10733995149610313211 7022701733740531908 12607421285256150967 3150035142075525156 7237564074025737894 379501402103781782 6759485780842365789 10316885145402467321 2492500930365099036 559645342803236211 3939842236323724012 5897458000880515335 15802726040237900234 5976825865657832287 2919679122017012802 14157528974903023918 3857817600279452247 9273148206571331627 7930849333667776817 9878229149462286238 3676155298722411544 11816894029149426345 15242247073328753720 17659748918885834698 12097664679912552948 16113464019598233747 3235981692531908749 246742886537863233 5603198586785468701 10842401359964171556 645572830802238846 14182821198510983684 14077868904433942840 16616504820064170149 805548442497202134 17015703682780028003 12087336904448041621 16809633914569875031 12083750863336382596 14449188667941432086 13827726731802132010 14338952053183374878 15957570869025351705 2046319501013524615 16220549873908643836 13530500099903967852 3714183721579424126 5864433364897384177 8605569426056694152 1650611491346647513 262265292129827871 1681592971232132142 8079106958641611372 6938105988834068577 3080074167718331492 2363957260438461654 10401440580616431719 11292550433972686851 14025628434435263130 16042120011502885859 9528511346704697075 7903685156892924300 8543136724150039216 17228198495669219226 8083574205605400209 10756847414261351190 7143141174105264019 14905113885252919643 15865303851329849400 18168649153592812892 13250766814127062432 4249079194227512527 16290187838815207445 13508986946076096018 8648797644772234387 2183397396802127830 16601454508104059216 8964271306435064285 11936886721087761052 5765214384649148701 3951887027951045955 9706284268293116453 15914417045466819998 13584593714332668223 7653808103389157245 17311386771190088760 9715241164955313078 6934833297066367294 13832125396949836016 1648233625891594934 7980950508944946385 13440848176939347713 6729033566025301023 14737944486822241770 7277412020702916973 7583795609585048538 480916997963770624 9068637576856067303 2880820392137720977 2455706436923731754 13997747838968213663 8912744627147160580 11804784005421584137 837882209980123270 8263463078795912500 7008485349590019427 255109960497603557 6698263195201722152 6187002009655880340 12419528066412100395 14463282830706386362 17350530300087556701 14730266929598870713 6075592947133084739 10574763918555114124 6157088841746788161 17038837389402102231 12245688232021148630 17780041250783603897 10293494768823022684 17075986948623543459 17630730516272092844 14520285125265319927 7600065606014975924 16378349035272919082 12199104828194659146 4944892751421700060 14155749935844437299 10036208568123583220 4718337858840874639 12638647496477540233 7274256940681154250 17940447201634386617 6480984201520639393 2698340777681768702 14452331087780311500 277
next_genome_id: 10100
next_species_id: 151
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 5, 21], [10, 8, 23], [11, 8, 25]]
  splits: [[1, 8, 10], [2, 8, 11], [4, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0124996867893894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4735019129822935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22097285500537323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04980058772440488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.297991673379486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.864770264395633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.419032987103817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7598285026318743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43647584574794385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5865939827671766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8546306197781848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12942523624020164, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0791090905179428, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2881201665220291, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28606077740878094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.643731307412893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8490344743265713, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6717295648500703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3149767215689664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21733457570531528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021756064813246184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29838239222659535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19666560626802218, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.035850270558291264, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2225665549125851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11813633475908764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8166061811183488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5963547322602365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4735019129822935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11988909871385706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.030729589737396146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2225665549125851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3182516277110256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0541952949730524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.806272893051894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1421246246173302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.013698150464469587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9947159173889936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34936929249574994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6205301262036288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2790028503346527, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5885110284661652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.297991673379486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21004909342131306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.643731307412893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.287761499882571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.862057877287059, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.864770264395633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0124996867893894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6550601834514733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18775422560642346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23153407908259105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22097285500537323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13505959777697576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2881201665220291, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06983322928286045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32485045646442345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.287761499882571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1714181607934078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0124996867893894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.273370556538396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30912584447167657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4735019129822935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8602871706645672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25715737107442377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04980058772440488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14418976478770115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5142015099362478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1733954480719524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.864770264395633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3578371459158856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.059583233785051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2352170706520189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7647464714522847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31764577861255894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0873276991310587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7165008636076456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04980058772440488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23161329371261224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32485045646442345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.643731307412893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21284563760813013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5483192981220246, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0124996867893894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4957005579204361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4735019129822935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22097285500537323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12884474544488556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04980058772440488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7310435229980725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.643731307412893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6959157472199065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8113013713606935, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1580163329545723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3131492774270571, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.02184222045032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0994060541575065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22097285500537323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4080291617957795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.935289563293437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10632771020209524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1489851429279086, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24474752324312082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.42004810429366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0124996867893894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4063495483488907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22097285500537323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10950332409230032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6552703645700461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1538597693749661, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.297991673379486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6497918602525614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4970369048782275, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2649167324082842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0124996867893894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2338846565808383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7076480618490932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4735019129822935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5295179875667189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04980058772440488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.297991673379486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8407989128256124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14627588342266418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4735019129822935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11988909871385706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3178710409942815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2225665549125851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2981875414597223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7512198255442033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4373779230222308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7255355837581919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.638126332229005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.693273776636533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5684708892607615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9834951153581248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41058995222761774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5976825125565359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9691568999095063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6311967317446556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0882412408538515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3307756354922464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4652617725567307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9021903920790872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8642478847033668, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.357589650947975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2188213512813233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8441502027406607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0200610070253517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9623300493039, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16398941812818635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7255355837581919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.678430617249183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.822448334066444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0689348498959967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1169014886158422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.053490588155272245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5363555639421587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9691568999095063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6311967317446556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9313244618681122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8082384181217215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7599731310412068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5178916897896695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8642478847033668, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.714677704923338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2188213512813233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6409901018402135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9500785714559776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9577311137395972, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5195467911438177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7255355837581919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1521557630394317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6099951549813794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.408220612434887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7245474343488134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41058995222761774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1298841702082478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9691568999095063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6311967317446556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31406730816020034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.541330958702672, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.277169367578243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9614647877403024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8642478847033668, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.714677704923338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2188213512813233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6409901018402135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05295443026670443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9623300493039, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3942884868771142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7255355837581919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.678430617249183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6099951549813794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9030485343646184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1169014886158422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41058995222761774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5363555639421587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1766146402010045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.561834139270023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7508492185295905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8082384181217215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7599731310412068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9021903920790872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8642478847033668, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.714677704923338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.142707551500921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6409901018402135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9500785714559776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.829541999910882, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4373779230222308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7255355837581919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.678430617249183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6099951549813794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5308302927241044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1169014886158422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41058995222761774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5363555639421587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1357517451741241, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6311967317446556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3173812512286207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8082384181217215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7599731310412068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9021903920790872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8642478847033668, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.714677704923338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3456980687903592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6409901018402135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9500785714559776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9623300493039, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6876244056068024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1889200164034535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3910105188190154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2585966648160918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1171670916403045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2946035196784336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9616279216623201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20767319026218117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3577098288811056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07044803352740814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8139129025997138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.649881388847106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9373254320758928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0475058772218295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9632684938389264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34034424199945984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08146453893433914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403265709660343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3910105188190154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9532589869815173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1171670916403045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2946035196784336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7064181389649016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1018327472480387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8268329731901953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07044803352740814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4827159471684057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.254112396920749, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.649881388847106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6957333359007776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8311108411568029, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.704000289982908, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.68613267522229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8452352735078184, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2559323705169114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1889200164034535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3910105188190154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2585966648160918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1171670916403045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2946035196784336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9616279216623201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20767319026218117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3577098288811056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22074871340665433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.426433020673544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8139129025997138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.649881388847106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.838230732436493, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0475058772218295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9632684938389264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3842753690506832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03562372752655241, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1889200164034535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3910105188190154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1586288252521577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9766947660716098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9111258518014685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2946035196784336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9616279216623201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20767319026218117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3577098288811056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07044803352740814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9542943497195546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8469205196412912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9373254320758928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9794282246468404, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9632684938389264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5573234918748777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6876244056068024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1889200164034535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3910105188190154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2585966648160918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7697680780331355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1171670916403045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2946035196784336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9616279216623201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20767319026218117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3577098288811056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07044803352740814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8139129025997138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.649881388847106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.079707905148318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0475058772218295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2965835665014183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34034424199945984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9830852184962826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4492607645107412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2585966648160918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11438775943606538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.193898508636047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8570487275325895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9958915546837095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1702447722592077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6120761613238677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12197885795599264, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3535668556552136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2704384371352142, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5932088073404376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.649881388847106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6528300027635416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41261418680697015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1187280733171139, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34034424199945984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8334762748118036, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.017466492800990663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4945719212053349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7172905128086864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22566601335726588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.467986763588816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1248462055863047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9918395439723442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26578684969486494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8052088102814403, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8684049434100582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4945719212053349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8360972978690406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0001536500301276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22566601335726588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.117311200289791, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.679771020838892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9512942796265148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1248462055863047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23244340662017737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4063526393850436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20849323756662055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8052088102814403, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8039496726024626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9527654382771183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.269621406556676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.418485466105753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07273561599599399, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.467986763588816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8017471827917544, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1248462055863047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8639039885401787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9918395439723442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1430451240279222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2040463434960746, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.017466492800990663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.899715928030133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7172905128086864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3246158324247977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22566601335726588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7609627462459665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.858909187336679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9918395439723442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26578684969486494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8703578434040042, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08401433751130383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9527654382771183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.502606691563439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9231025100359795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14680410989240233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7122827871467954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6486107889449875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1248462055863047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1042404573999787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4038439624139905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7555897176034678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3064289928152384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26578684969486494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6945062725440507, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963886806387505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7632745235709941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9837368273178029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3800681125519222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1368006384269896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.467986763588816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2674657238744391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2786314920393624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0270347772345603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6968262794045947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1093764426571284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20849323756662055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8052088102814403, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.017466492800990663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4945719212053349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.183381856060198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6952953008696487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5753317743237442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7088545720537245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2720292272607987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9507039778990958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9918395439723442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9785641005749834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8052088102814403, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.897867247398013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08401433751130383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9527654382771183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7172905128086864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.181808290221468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5753317743237442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7122827871467954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.668120816759151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3110648085049945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3856140322055781, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9918395439723442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8548403868023731, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4066198476126652, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.017466492800990663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7847917057632734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7229998718719886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22566601335726588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4207777711736855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9541960612274556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9918395439723442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7613627872535568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26578684969486494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8052088102814403, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8684049434100582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4945719212053349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7172905128086864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8429275711691013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0948639794988182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10635007618997924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.467986763588816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2674657238744391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1248462055863047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6995442057144923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24353504382072272, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26578684969486494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9107795647025763, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022883421588802577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4945719212053349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7172905128086864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22566601335726588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.467986763588816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1248462055863047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2840450767763465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8928745834690304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26578684969486494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5695671147494303, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2108799448701584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08401433751130383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4945719212053349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.269621406556676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6952953008696487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22566601335726588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.467986763588816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.668120816759151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0591716415711732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1248462055863047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2072552456057526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9918395439723442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3064289928152384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.26578684969486494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5706272430012902, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341746326671206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.963286109798507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6900236061981713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7579980382922624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.470868412857655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6491949733519273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.867567778061643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39504669182645563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2814745147132045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3385199771338504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.005444889857498247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2660032969188915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.45905597605422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08765597684903981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8251105478205687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4645348380139651, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6505440528391871, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06344953037369971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.963286109798507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15109227950393353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86940133598668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5870115095987063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3155300408203308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9250406523713384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9436911518507933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9374590624800003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06812406352837969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.005444889857498247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2807149445170234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.45905597605422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2777606131804134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8251105478205687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.329019401582577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5759207267011814, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6926142425020414, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341746326671206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.963286109798507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6900236061981713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6935436425874897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.470868412857655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6491949733519273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.867567778061643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39504669182645563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2814745147132045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3385199771338504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16072069120741506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5700093593475322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3114893169288971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.45905597605422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.310004035777135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05703059871457272, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.94143044248502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5158107027203003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4645348380139651, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6505440528391871, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341746326671206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5100894548240167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00791272714666702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7579980382922624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.470868412857655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9967420278743113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9250406523713384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2483263500956317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2814745147132045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19696618953214617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.005444889857498247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2660032969188915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.45905597605422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5175742073003966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4425104045582937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41970670308977787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6926142425020414, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7638543725833764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9705887950690182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2996330956705128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6935436425874897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0289421752367767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0754650861745363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.532300897080978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2659255321265164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5841977537853342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27225379319955273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03474014385165988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5700093593475322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.981248571046128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9587103185063643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3868048566721296, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2490951254020592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6996215253541751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6505440528391871, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341746326671206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.963286109798507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13753726685321377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6481261649748151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.470868412857655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6491949733519273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.532300897080978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2659255321265164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0022810596867457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3385199771338504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28454274334938623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2660032969188915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.2330781224334615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08765597684903981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8251105478205687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6996215253541751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6505440528391871, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341746326671206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2117086664800203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6532191857766271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6309050909741034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.470868412857655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6491949733519273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.867567778061643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39504669182645563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1880872228438917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3385199771338504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5570772385770392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2660032969188915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.45905597605422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08765597684903981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8251105478205687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4645348380139651, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6505440528391871, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7638543725833764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3822405931862143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1995726578998429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7649849550380489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.470868412857655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7515648184781516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.532300897080978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2659255321265164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.563500208282589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27225379319955273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03474014385165988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2713699369902963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8062389420650289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.6653393276727058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.426825849034283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08765597684903981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1187627570465242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6996215253541751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6372775355604073, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341746326671206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.963286109798507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05137105940396891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.438278417223831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2217848339716506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9967420278743113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9250406523713384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28451283960348667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6675123006359975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.036013689512700814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.005444889857498247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2807149445170234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.45905597605422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12403821468447085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8251105478205687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2560524908288564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6926142425020414, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341746326671206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.89138679340373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1128256513658141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6935436425874897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.470868412857655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7515648184781516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.532300897080978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39504669182645563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2814745147132045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3385199771338504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30329581979449083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5700093593475322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.45905597605422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08765597684903981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2490951254020592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6996215253541751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6505440528391871, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7638543725833764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2996330956705128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3643439397556948, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.470868412857655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.209048168970922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2671587020621617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2785419116749111, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.774069273091707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6672322187678648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.005444889857498247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2807149445170234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.981248571046128, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5562071880544389, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8251105478205687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3290457750872981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6926142425020414, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2464279382783612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43830674266347824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0892317749938485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.460504501344851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4529901379584471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13222162900449674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7956383689491537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8268402978094227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5557533680843223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8719982438566749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19687625605619744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.050794067547371924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.637454127718192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9039902917821798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3837684302293114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10049884961905883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5969478987241672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17956796255966534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.882746748610219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.743832503158579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0822208004004571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5343421985253165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20997939328418352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1318061462417971, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.730037963907656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4061559243347428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1336531355258055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2735891391221524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5955537159399504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3216865347246087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4674345653573937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5106224626761888, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7746312825813396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8177205542305421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44137664384963743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4977192218450699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.199181336769116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.86852940750769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0035846987547095144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9163560076547475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4154204628139973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7192154310072905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6506160855241634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38228536242602507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2507737371312817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2922298077789351, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6612573549384039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9546976637125186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21921239300219664, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.009253959185374472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6690245140387978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47474362062363723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5897925766357583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21691018121670447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26209522313798855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34810885767238725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.030406781896724633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1811716031299653, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.219793248024148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0800044492146748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.60253296089698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.791537406343294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5471186259289842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0176969950351595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21181477005770566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3347760516592195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5131865278380775, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9200768207373293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.642404814153595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25923812588664674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0559875371257226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.187590800467507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1502132603058257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6061533178106026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.523156534231898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9594009920151967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203949311411596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6047600295203204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10962594274557325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.23075138660632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5743976594612934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4526575242517381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9680027330719327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.159229726784432, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6035594012156689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4282877244836537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.347342644903897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.552218924141674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7765790717891297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6065918849633376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.399500610591811, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6288116202766509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4567159229376707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5258569310176104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2800680824008797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8789090341802808, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7148432682324665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.260459500805219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0072704590663923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17731780908505923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.692023629594312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9356920904794013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6876244056068024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6119418410965247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7086875868382325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7826589207879446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0135003232034947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3067611372078827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4383704663367662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.344798360471937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6222394222309628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6717283219892702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2135355333224083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03695100533833462, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15479522961733405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1381809829425107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14539411667322022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6119418410965247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1575632374795333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7826589207879446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5403472374120778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0631733845230615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8253098354692703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.344798360471937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0320961321304718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6717283219892702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.433429114868064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8114017901251892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11683136301091607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1381809829425107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6876244056068024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6119418410965247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5582227215253894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1575632374795333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7826589207879446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.203048611532678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0631733845230615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4383704663367662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.344798360471937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6222394222309628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.705040219966667, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20100931065916183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6717283219892702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7379655520465147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8114017901251892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15479522961733405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1381809829425107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4696872963953256, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6876244056068024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6119418410965247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07638261546443414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7826589207879446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0135003232034947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3067611372078827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4383704663367662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.344798360471937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6222394222309628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6717283219892702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2135355333224083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4108545731809188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15479522961733405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5901355763681666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5117704066135274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6119418410965247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1575632374795333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3238143625288061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.203048611532678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3067611372078827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4383704663367662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.344798360471937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6222394222309628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6717283219892702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7379655520465147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03695100533833462, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15479522961733405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1060173809732503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0935782448427952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.243935315804963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1575632374795333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7826589207879446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0135003232034947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0631733845230615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.437944994631874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.344798360471937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6222394222309628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6717283219892702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7379655520465147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03695100533833462, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8031702233268787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1381809829425107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6876244056068024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6119418410965247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0527977543038536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7826589207879446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.203048611532678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0631733845230615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4383704663367662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.344798360471937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6222394222309628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.88867593790985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2991011339077736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6717283219892702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2135355333224083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03695100533833462, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.067713920121374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1381809829425107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5997561744725743, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6876244056068024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9851185960615323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1575632374795333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5052942679466036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6589121718884299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0135003232034947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0631733845230615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5399175464915159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9925216080792856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6222394222309628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9537391323018025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6717283219892702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7379655520465147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8114017901251892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15479522961733405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1381809829425107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5589953450801315, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2522827257989664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5372415072732735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6495447519815851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7086875868382325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8707317926109612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7826589207879446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0135003232034947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3067611372078827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4499439848230902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.344798360471937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6222394222309628, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20795947875670417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0734992182670138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2135355333224083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03695100533833462, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15479522961733405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.041996362881036586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.991231477530582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4220097029293302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46706722494998143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6799768988412307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9550383851449902, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.749434371612774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7817185215540575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2680919822014583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4776676510412283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.335053982695375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6408775823458871, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2136929902931164, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18874097280241853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7713251103662544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5421062274254088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7170117508064556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3646759836632969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6424117292273954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6058912189745752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.672758213964329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6578301561213817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03406362948639785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8137099448808685, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0644144869743684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7669651352753593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8405863510489824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6064323738184563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.737286170122629, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4363213793406042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32894153165436557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.912963200881351, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9060636919673157, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.629230944025281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14376604615517274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6097410259153598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4998013347143707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6185460128922943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2053765210138856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5752557927087465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.628592633072461, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.286008156990172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06537291402319823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0796704045252667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8124287061865955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7860455252296283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15969104117587984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3745274799230804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09459947397838708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5579090828608816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.165111221185009, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0577546794053803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5362991399628199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6221282803732181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9646795821713163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3407359475100016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9431364933648676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7281588515571896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4934234152062239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.727407973234319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9916432033481927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.986890375743098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.747774137489359, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7501361084889944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.698632126335988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23127372240945987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8270232700314715, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.563675933851754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.209736246542136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8288725694806103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22559996791536213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8838623411706354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2746066840235324, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.089448022342272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1437639276558202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7746105171531942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5902814077963443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.417246962108885, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0492823333988055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9317263490361545, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.146542814594294, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7760679105372719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9637971276821796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.098474992926457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9630299863078654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3122610401347341, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.24205707552828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3392779865697596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.00581321868356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.964111680844107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.302393449803931, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5208147171538715, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08483538252788048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05133569757111722, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6885009847823207, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.884870501954217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4405615624283234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3028019900263876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.241968763502177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4713568569383889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7616489123250937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30355943981255606, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10671445265705382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9452882952187538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3901547101522096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00685099281805257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.752510465079097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6555419070377604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4919535613901801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41967077074580983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.648325369698371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9343641579479494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2659255321265164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07253034354977986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3918256355606218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.311013441669088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.801335708511784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4758495946929216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07407807881110012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8271755680942987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9002477729595301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.239013163915211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.527730051250316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9873275824153319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34292324168895516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.380429410573018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9343641579479494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7845165193169835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07253034354977986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2248097414081514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2866146573361688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7453436101999458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7295736551205392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8723526110770992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8977501887253336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07407807881110012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8271755680942987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33782352978738006, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34725764881784804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4919535613901801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41967077074580983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8171416329781271, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9229230594376314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26932558463760536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07253034354977986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3918256355606218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.311013441669088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.861652543271654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2980496846149833, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6634101226449953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6555419070377604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8531308619047272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5985454979237573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3410962210748636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09733847903499648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9343641579479494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6993354748517913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26932558463760536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2572482045452193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3918256355606218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.311013441669088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7295736551205392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7486106423202553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12152087816392698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07407807881110012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9264449860625854, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6460607424842896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6555419070377604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4919535613901801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9053448669831796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41967077074580983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.194485622270056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2230986330885174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6005440656782677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26932558463760536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3918256355606218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.311013441669088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9014196709470448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4912865404244893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07407807881110012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.264907800183795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8513044472692786, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9728760363883238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5568745740934757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39154931933536574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.648325369698371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9343641579479494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2659255321265164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07253034354977986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3918256355606218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4873157108001349, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8004453203059436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.801335708511784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26557597968333013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8918615625797577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4758495946929216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9806377538007403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8271755680942987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9002477729595301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6555419070377604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4919535613901801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1871449938774357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41967077074580983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.648325369698371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.544924878934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34127284233723115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26932558463760536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0692580773551508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0624240495885369, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.311013441669088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7295736551205392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07407807881110012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.03837844237988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8513044472692786, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6555419070377604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4919535613901801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29552596077069426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41967077074580983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.648325369698371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4492525517071675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.182215216972905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36800824840164853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14301499531658374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0692580773551508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8652950971187052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7295736551205392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48030206036074047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9876834164264898, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.329132104605086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8271755680942987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05100794872332954, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8513044472692786, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6555419070377604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4919535613901801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9873275824153319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41967077074580983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7510638586583482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2230986330885174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26932558463760536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0692580773551508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2635230027116522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7295736551205392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07407807881110012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8271755680942987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5849849390522818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8513044472692786, enabled: true}
species:
  - id: 0
    best_fitness: 16.871242486576932
    last_improved: 29
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.864770264395633, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1580163329545723, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3131492774270571, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.31671184991562573, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16874642844820725, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.12942523624020164, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9704865667602489, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2881201665220291, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.06983322928286045, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2920612425423148, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.42004810429366, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6821048257133737, enabled: true}
  - id: 95
    best_fitness: 9.026955410256647
    last_improved: 98
    created: 67
    members: [10013, 10014, 10016, 10017]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4373779230222308, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6241059155589621, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0325010366637533, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6099951549813794, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.366233644872535, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1169014886158422, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5820543554736874, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9337615938456543, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.0759688026160481, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.6311967317446556, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.6250600016088654, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.8082384181217215, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.786366735756137, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.20594189814455172, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.17176956460659265, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7409403119947824, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.2188213512813233, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.5224273594040616, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.35179759555285, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9623300493039, enabled: true}
  - id: 98
    best_fitness: 9.670704611214335
    last_improved: 94
    created: 69
    members: [10018, 10022, 10023]
    representative:
      id: 9943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9830852184962826, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1889200164034535, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.2068497526228974, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2585966648160918, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.11438775943606538, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.193898508636047, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8570487275325895, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9958915546837095, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.21842087944202232, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6120761613238677, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.12197885795599264, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8216412646118929, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6373678295105384, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4606960103375781, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.649881388847106, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6528300027635416, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.41261418680697015, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1187280733171139, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.34034424199945984, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.8334762748118036, enabled: true}
  - id: 118
    best_fitness: 11.069218211910457
    last_improved: 97
    created: 79
    members: [10024, 10025, 10026, 10027, 10028, 10030, 10031, 10032, 10033, 10034, 10035, 10076, 10081, 10085, 10090]
    representative:
      id: 9952
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3427848177002788, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6738008885574139, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1830980074528297, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7172905128086864, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2783634186111482, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.43759350384634826, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.05489924918001, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.04041453791212013, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.7050992581620714, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.918715289341623, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.8728743347477868, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.678712370869372, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.53185978141555, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.26578684969486494, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0702098589613285, enabled: true}
  - id: 128
    best_fitness: 14.865280105697867
    last_improved: 91
    created: 87
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.74603612523058, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.5442620614230247, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.00791272714666702, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7579980382922624, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1748142510978554, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0768256664682245, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.5347854220469506, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.28451283960348667, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5502570130151117, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1367382855761008, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.005444889857498247, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2807149445170234, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6257506439787864, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.7376885537517253, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.477781479945322, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4214439164715477, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8251105478205687, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.418023389988982, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4576437260402209, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.6926142425020414, enabled: true}
  - id: 131
    best_fitness: 5.912742961376529
    last_improved: 98
    created: 88
    members: [10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.112275049966677, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6066217653110938, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9109778924353533, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.18955319349963617, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0293845710954868, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.144573194581234, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2609323114262217, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.23148005627970097, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.61687492499467, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.000026166930914, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4006063152320105, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5168499464370473, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2930786368385756, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8747874637274431, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4047773609086529, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.14048000373463837, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06657448178808564, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8071391211705896, enabled: true}
  - id: 142
    best_fitness: 6.701136499532353
    last_improved: 99
    created: 97
    members: [10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072]
    representative:
      id: 9995
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9179957030079243, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.192912189383314, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.35436933731964926, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1575632374795333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5620492769205727, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.210201550651521, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6425928258461795, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0631733845230615, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5307161371022042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5113404030292983, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.15673105072807075, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.648568689210745, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8533688851626133, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.984763098977603, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6943818178785157, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.15479522961733405, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9969453422934687, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.3609361921522867, enabled: true}
  - id: 146
    best_fitness: 3.4374753849390722
    last_improved: 99
    created: 99
    members: [10073, 10074, 10075, 10077, 10078, 10079, 10080, 10082, 10083, 10084, 10086, 10087, 10088, 10089]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6091839655971714, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6142124522576362, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0109775291163823, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.008018863901866, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4650010134377058, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6485933403724363, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7419404696177223, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.6111257192581747, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1683434148327179, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3846945239295363, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.47483304512672003, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.8418103715658396, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0502818508504455, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23326476597796353, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0978556632965732, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.91426282349651, enabled: true}
  - id: 148
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10015]
    representative:
      id: 10015
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5195467911438177, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7255355837581919, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.1521557630394317, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6099951549813794, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.408220612434887, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7245474343488134, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.41058995222761774, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1298841702082478, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9691568999095063, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.6311967317446556, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.31406730816020034, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.541330958702672, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.277169367578243, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9614647877403024, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8642478847033668, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.714677704923338, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.2188213512813233, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.6409901018402135, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05295443026670443, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9623300493039, enabled: true}
  - id: 149
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10019, 10020, 10021]
    representative:
      id: 10019
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.08146453893433914, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9403265709660343, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3910105188190154, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.9532589869815173, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9619297858368698, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1171670916403045, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2946035196784336, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7064181389649016, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1018327472480387, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8268329731901953, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.07044803352740814, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.4827159471684057, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0900157090988798, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.254112396920749, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.649881388847106, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6957333359007776, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8311108411568029, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.704000289982908, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.68613267522229, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.8452352735078184, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10029]
    representative:
      id: 10029
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.3675403200816927, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9963886806387505, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7632745235709941, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9837368273178029, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3800681125519222, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1368006384269896, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.467986763588816, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0656069024853223, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.21541707137439525, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2674657238744391, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6614600283867935, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2786314920393624, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8059772546607946, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.0270347772345603, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6968262794045947, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1093764426571284, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6377143191483248, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.20849323756662055, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8052088102814403, enabled: true}
champion:
  fitness: 16.871242486576932
  generation: 17
  genome:
    id: 1765
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0124996867893894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4735019129822935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22097285500537323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04980058772440488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.297991673379486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
history:
  - [0, 8.842972516070468e-05, 9.451731049934936e-07, 8.811110717123037e-06, 0, 71, 3, 6, 20, 0]
  - [1, 3.220873306955794, 0.03641706703194626, 0.3214132265167528, 0, 120, 3, 6, 20, 0]
  - [2, 3.220873306955794, 0.09323498803766002, 0.41134566211248624, 0, 200, 9, 6, 20, 0]
  - [3, 8.12303903158507, 0.53597057275449, 1.4709633035339105, 0, 391, 6, 6, 20, 0]
  - [4, 8.12303903158507, 0.8465408495743175, 1.881086148842661, 0, 400, 5, 6, 20, 0]
  - [5, 9.98380481915784, 0.9312680701193365, 2.1625286543980655, 0, 566, 3, 6, 20, 0]
  - [6, 13.631122076991641, 1.021550547671568, 2.509884248786836, 0, 631, 5, 6, 20, 0]
  - [7, 13.631122076991641, 1.2449852260716812, 2.514475598664568, 0, 758, 7, 6, 20, 0]
  - [8, 13.631122076991641, 1.0515058386313658, 2.4138697016890287, 0, 869, 9, 6, 20, 0]
  - [9, 13.631122076991641, 1.3224610346992804, 2.715445587202531, 0, 944, 11, 6, 20, 0]
  - [10, 14.459352456756482, 1.5728189668235415, 2.9443076399058445, 0, 1008, 9, 6, 20, 0]
  - [11, 13.75361832992217, 1.3068213644929239, 2.6508642372205298, 0, 1192, 4, 6, 20, 0]
  - [12, 13.75361832992217, 1.0845231125933659, 2.652492602216039, 0, 1284, 6, 6, 20, 0]
  - [13, 13.75361832992217, 1.1746407768818568, 2.8105142370062333, 0, 1300, 7, 6, 20, 0]
  - [14, 13.75361832992217, 1.284000590497384, 2.6851850812595264, 0, 1400, 7, 6, 20, 0]
  - [15, 13.75361832992217, 1.3479192112177918, 2.669904092751661, 0, 1500, 12, 6, 20, 0]
  - [16, 16.01882057664469, 1.7413161426048738, 3.6188248167288073, 0, 1659, 9, 6, 20, 0]
  - [17, 16.871242486576932, 1.4442530378099137, 3.268741518326128, 0, 1765, 10, 6, 20, 0]
  - [18, 16.871242486576932, 1.7568795039597398, 3.709505764379822, 0, 1854, 10, 6, 20, 0]
  - [19, 16.871242486576932, 1.824059396368333, 3.5945203728682293, 0, 1960, 10, 6, 20, 0]
  - [20, 16.871242486576932, 1.7488045038302982, 3.605724106448236, 0, 2056, 9, 6, 20, 0]
  - [21, 16.871242486576932, 1.333033249549675, 3.1258256382612055, 0, 2136, 8, 6, 20, 0]
  - [22, 16.871242486576932, 1.6191933451294758, 3.2973889072395743, 0, 2239, 6, 6, 20, 0]
  - [23, 16.871242486576932, 1.74523893220353, 3.617971714966336, 0, 2362, 7, 6, 20, 0]
  - [24, 16.871242486576932, 2.0499953509083664, 3.672854010740424, 0, 2456, 8, 6, 20, 0]
  - [25, 16.871242486576932, 2.345829957729676, 3.8247972540377484, 0, 2544, 8, 6, 20, 0]
  - [26, 16.871242486576932, 1.379177884243511, 3.2185451621291996, 0, 2661, 9, 6, 20, 0]
  - [27, 16.871242486576932, 1.9543278458343512, 3.4382582969591615, 0, 2729, 8, 6, 20.01, 0.01]
  - [28, 16.871242486576932, 1.6149827380317954, 3.1613611062797, 0, 2815, 7, 6, 20, 0]
  - [29, 16.871242486576932, 1.6882598932024344, 3.350449446321831, 0, 2922, 8, 6, 20, 0]
  - [30, 16.871242486576932, 1.548392432504177, 3.1127632385362904, 0, 3000, 6, 6, 20, 0]
  - [31, 16.871242486576932, 1.3288423793403243, 3.004145581268428, 0, 3100, 8, 6, 20, 0]
  - [32, 16.871242486576932, 1.4051709630282616, 2.751686813854516, 0, 3200, 8, 6, 20, 0]
  - [33, 16.871242486576932, 1.4384717238343727, 2.8590316946330754, 0, 3300, 8, 6, 20, 0]
  - [34, 16.871242486576932, 1.83633295826607, 3.1829109629326755, 0, 3400, 9, 6, 20, 0]
  - [35, 16.871242486576932, 1.6743013778633826, 3.0816337889821193, 0, 3500, 8, 6, 20, 0]
  - [36, 16.871242486576932, 1.9123305015259484, 3.0732924130739865, 0, 3600, 9, 6, 20, 0]
  - [37, 16.871242486576932, 1.6742614026583786, 3.1001796004801356, 0, 3700, 7, 6, 20, 0]
  - [38, 16.871242486576932, 1.7452969295651815, 3.1148402851875554, 0, 3800, 8, 6, 20, 0]
  - [39, 16.871242486576932, 1.4870504946776848, 2.877742356079644, 0, 3900, 6, 6, 20, 0]
  - [40, 16.871242486576932, 1.6130566026340016, 2.927339129577913, 0, 4000, 7, 6, 20, 0]
  - [41, 16.871242486576932, 1.6839272429400132, 2.9004967020884127, 0, 4100, 7, 6, 20, 0]
  - [42, 16.871242486576932, 1.6568694757230344, 2.909090696628432, 0, 4200, 9, 6, 20, 0]
  - [43, 16.871242486576932, 1.8075912058633878, 3.0328066964346685, 0, 4300, 8, 6, 20, 0]
  - [44, 16.871242486576932, 1.7801553343267402, 3.20356026024963, 0, 4400, 7, 6, 20, 0]
  - [45, 16.871242486576932, 1.560889052329693, 3.0716432670519187, 0, 4500, 8, 6, 20.01, 0.01]
  - [46, 16.871242486576932, 1.9084192634092256, 3.4068897934891558, 0, 4600, 9, 6, 20, 0]
  - [47, 16.871242486576932, 1.556844850403487, 3.0824072241187683, 0, 4700, 7, 6, 20, 0]
  - [48, 16.871242486576932, 1.8987184776056403, 3.4990568077579884, 0, 4800, 9, 6, 20, 0]
  - [49, 16.871242486576932, 2.0361063576951905, 3.472149744327236, 0, 4900, 6, 6, 20, 0]
  - [50, 16.871242486576932, 2.5477154708182392, 3.9881275163499383, 0, 5000, 6, 6, 20, 0]
  - [51, 16.871242486576932, 2.2187295468581696, 3.6568912227963657, 0, 5100, 6, 6, 20, 0]
  - [52, 16.871242486576932, 1.6777427990158895, 3.3961249655614667, 0, 5200, 6, 6, 20, 0]
  - [53, 16.871242486576932, 1.7558667286640062, 3.3255532169850537, 0, 5300, 7, 6, 20, 0]
  - [54, 16.871242486576932, 1.6640129338298977, 3.345497182982628, 0, 5400, 7, 6, 20, 0]
  - [55, 16.871242486576932, 1.5703599537706756, 3.4569164874282556, 0, 5500, 7, 6, 20, 0]
  - [56, 16.871242486576932, 1.8078870187475176, 3.553257345464737, 0, 5600, 10, 6, 20, 0]
  - [57, 16.871242486576932, 2.1467242002024918, 3.8625932644457266, 0, 5700, 9, 6, 20, 0]
  - [58, 16.871242486576932, 2.0257219900199974, 3.7560129662203776, 0, 5800, 7, 6, 20, 0]
  - [59, 16.871242486576932, 1.8437766094492753, 3.3854892766110223, 0, 5900, 6, 6, 20, 0]
  - [60, 16.871242486576932, 1.4253405764195872, 3.1389369643922054, 0, 6000, 7, 6, 20, 0]
  - [61, 16.871242486576932, 1.738490056819849, 3.298338836348788, 0, 6100, 7, 6, 20, 0]
  - [62, 16.871242486576932, 2.066051427773834, 3.721887905007419, 0, 6200, 5, 6, 20, 0]
  - [63, 16.871242486576932, 1.9550108479363337, 3.5047738698486532, 0, 6300, 8, 6, 20, 0]
  - [64, 16.871242486576932, 1.840527077007943, 3.5358032246139155, 0, 6400, 10, 6, 20, 0]
  - [65, 16.871242486576932, 1.9125292947018153, 3.377248604189523, 0, 6500, 9, 6, 20, 0]
  - [66, 16.871242486576932, 1.4145526631623817, 2.873696976764906, 0, 6600, 9, 6, 20, 0]
  - [67, 16.871242486576932, 1.8005489713666762, 3.058544722477407, 0, 6700, 9, 6, 20, 0]
  - [68, 16.871242486576932, 1.269125788373914, 2.773484504056957, 0, 6800, 6, 6, 20, 0]
  - [69, 16.871242486576932, 1.1603944739148702, 2.5412150323409777, 0, 6900, 6, 6, 20, 0]
  - [70, 16.871242486576932, 1.0131312254127105, 2.6855615435884683, 0, 7000, 7, 6, 20, 0]
  - [71, 16.871242486576932, 1.489294969920387, 2.8700727121678224, 0, 7100, 11, 6, 20, 0]
  - [72, 16.871242486576932, 1.6338153463167564, 2.9425719937558035, 0, 7200, 10, 6, 20, 0]
  - [73, 16.871242486576932, 1.5109173352644911, 3.1279838300125413, 0, 7300, 8, 6, 20, 0]
  - [74, 16.871242486576932, 1.553602188472426, 3.0656758547775382, 0, 7400, 9, 6, 20, 0]
  - [75, 16.871242486576932, 1.2632791423874554, 2.642328666827947, 0, 7500, 10, 6, 20, 0]
  - [76, 16.871242486576932, 1.8921384206923324, 3.3292711095145933, 0, 7600, 11, 6, 20, 0]
  - [77, 16.871242486576932, 1.6313702915244275, 3.1868523570280467, 0, 7700, 11, 6, 20, 0]
  - [78, 16.871242486576932, 1.7989188788157255, 3.397062640694385, 0, 7800, 10, 6, 20, 0]
  - [79, 16.871242486576932, 1.5231080986472088, 3.017040337756132, 0, 7900, 11, 6, 20, 0]
  - [80, 16.871242486576932, 1.8340493674385479, 3.107761559626002, 0, 8000, 9, 6, 20, 0]
  - [81, 16.871242486576932, 2.1279882560886954, 3.553563402697871, 0, 8100, 8, 6, 20, 0]
  - [82, 16.871242486576932, 1.5878922537149418, 3.1052195828441436, 0, 8200, 10, 6, 20, 0]
  - [83, 16.871242486576932, 1.5826580776940011, 3.062735358711791, 0, 8300, 12, 6, 20, 0]
  - [84, 16.871242486576932, 1.9362429579253364, 3.374630919947396, 0, 8400, 10, 6, 20.01, 0.01]
  - [85, 16.871242486576932, 1.584872574366075, 3.2792572576871306, 0, 8500, 11, 6, 19.99, 0.02]
  - [86, 16.871242486576932, 1.6104217310706872, 3.2085728419142514, 0, 8600, 9, 6, 19.97, 0]
  - [87, 16.871242486576932, 1.4633496227240537, 3.1648763013544405, 0, 8700, 11, 6, 19.97, 0]
  - [88, 16.871242486576932, 1.6456500128771179, 3.1383731379506288, 0, 8800, 10, 6, 20, 0]
  - [89, 16.871242486576932, 1.487785529067675, 3.111375264403241, 0, 8900, 9, 6, 20, 0]
  - [90, 16.871242486576932, 1.4654957140076248, 3.014642446660722, 0, 9000, 9, 6, 20, 0]
  - [91, 16.871242486576932, 1.9950365990143206, 3.559146448074692, 0, 9100, 10, 6, 20, 0]
  - [92, 16.871242486576932, 1.4066097696537565, 3.193365628728802, 0, 9200, 10, 6, 20, 0]
  - [93, 16.871242486576932, 1.8327047391261706, 3.3464281371471607, 0, 9300, 10, 6, 20, 0]
  - [94, 16.871242486576932, 2.117603460843097, 3.557612222308374, 0, 9400, 10, 6, 20, 0]
  - [95, 16.871242486576932, 1.6903653846524171, 3.1446941256066183, 0, 9500, 8, 6, 20, 0]
  - [96, 16.871242486576932, 1.5467779020748926, 3.279909312596865, 0, 9600, 9, 6, 20, 0]
  - [97, 16.871242486576932, 1.7430391350659724, 3.3871901200979178, 0, 9700, 9, 6, 20, 0]
  - [98, 16.871242486576932, 1.5682749136929892, 3.133122719529781, 0, 9800, 10, 6, 20, 0]
  - [99, 16.871242486576932, 1.8540067788395849, 3.4089408064765916, 0, 9900, 10, 6, 20, 0]
# checksum 162c91f7f59fe9d9
