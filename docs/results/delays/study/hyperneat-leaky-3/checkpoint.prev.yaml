taugait_checkpoint: 1
generation: 99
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

rng: 11701080612321463648 17544125346749801386 9518678042879495490 7932651786792015929 4338196193109296163 1658540313118879222 7542861466988440199 3348931778037126606 7706852053412239648 257519016688572579 9676156616768022835 14797160545440385671 15457342921075260692 6303166081898030627 8069810006392488924 15825922302887192792 10271123429466124581 11442518852036197688 2955024008602616453 15419564332371701504 6645864491745159782 14429727736010093304 3700238747536563470 12868751727954376861 17154981965631038494 5414194871625248092 12342164805159285665 10123904646658978200 1742272378935232936 5380843512163309671 16322694330973047553 1562249225218799167 10213826908866012634 1528224893532513673 6092378404537733262 12256488860454477958 13846004719761984279 12874419580362993235 1302615256325848635 5513526456618123409 445771660561657603 7865474558931985754 7611347068994841840 619100609751602488 13200970983302561408 6009775115684229864 5719081939584904203 18173998551569518834 15350892184656085435 1583487249189690230 9028522365505920027 12124042422155267696 15547326314047960580 9973071311809727060 6188992065264192203 17984745131106088113 7714403539841567809 3430482766957779792 13726180701422074338 18370955604119784570 7852707703735706439 4631141668518268208 4860939264236452574 2890681077703485936 18271225170326886587 13722013939319474289 10265005823574055220 1464408344933315398 6336487079005765362 17734569243696607802 785329935359079523 15537159810154716031 12109551950463095230 4109830016858749688 17824415888056584940 7880042150144941083 7466593955688061666 6458542187553970356 864605246536240758 14452866566193562118 10260984526171593547 10328210339239685393 8002932975984438010 10872157832926195372 20468404462885907 11006984081559449289 13849960210841281322 7552001288928941266 18137847879474482061 1559379396594070582 18122475690274948966 2502847455565785408 17946580232735788962 13727968779033777500 10052538419921202992 4662098299244967263 2559684592518868354 14174974934556058633 16341799458619681850 16265217989879807328 14173475830462110966 16810662097023658748 7152138824396286893 8410876349405075029 14859711966874141965 7729591258751708342 4811447637611482638 8180833643352376466 7109376762480754733 12836839254614532962 4007545212079260273 8637466175282793286 1147391088219746642 6519717850523768982 11676291133595173497 4990587385247696674 1638107509389838241 857320452443721116 1447482272671381489 10898737027265827228 3723460359466279088 16536699328732705264 1410682094051539673 8884488172282001579 2408608592888613762 1026843478800558338 11322058160383430126 7444305161559448404 3885637467908499844 3112408062214158795 2693936439518349743 17131223277453289425 8000698119657604649 15667799388136333093 14980166924668646192 6619457575244998959 9733985372540945646 14141276547694413460 11652248688266580136 12256596857006730489 7843585563268370655 14862621453385240769 12051323445393622026 16445773310279349707 7164218986200569828 3732971352678400500 9694742550037494873 5023851127451853389 5988617766425161724 10676422040516497118 4946215959785640651 13316540587568198150 14089120202172988863 1531989291831971040 67226193271878134 13120187805109002056 9828452162023294276 7843960076056790630 4999859685652787438 16875959448462955391 534912358513267821 17632188958343777420 10747605207073041880 316326391872607460 11763765579565416383 7234770182335561 17839608930263950261 11862575964194328825 5815359790215307928 7258670266612975538 9215331099076263320 10691065316439017891 6780823949558523450 14860340562762528601 3277459355780822880 13768271729062409078 5994344821611233058 16850133459312861082 18408532432625617791 2829914594882262532 11292817234344449087 14832345289256167669 12423686420700495899 10169793270591335893 13440757893844347518 942940166374118961 4624060294145269082 6597496242042180138 17975369953695936341 9305286528003404662 5108261967384295997 17622936314813467096 9517784338719245746 6753663403581152573 1847444302639997658 1646683684589380152 15457759014866862822 15968681040696771188 14854818818755712725 5021122740321075132 8176385218718215658 4098621269202770796 9126900001308638891 2364002888498177349 10497597283862963860 5176950119579619787 8761196638099081695 11343787148101388008 3660146034756796301 1786677436675099867 10738930156247109575 5077939968904857790 12863408815489622005 3721898359217832755 8796734604509324272 7962141662740966409 14969391615474003095 6549440346661330907 18409287004217913647 18200718854867713141 10488258706918937697 4629176800560356031 8479462409643025460 16150364012812340916 12364057931223727088 12229643155490503551 8290693191293926744 25834093965480720 3371435118131938417 11525058736119377054 10160158110942119986 6993783461072936150 5682222300062914010 11491743653450537000 5584865621024568647 1550789483413246375 5336918568978067340 6650891357906971760 9594562138549421703 13322861100125704582 9019375465146060684 5465854953049171724 13431480079141833931 11880133922437935181 14726546575872232367 2488473692907013966 17752134731580067641 12918234198105797866 11659538252534153933 15123307051512975067 11593988937448552134 1017121699287406624 9814033329340626015 18363365346748547950 17291627456620284339 1817017033328589767 5987935124107231131 6214657300646909900 15787503163392599061 821386168306190633 17059247372612511446 14353282811188112024 2585551394288805256 6883306771824840473 9176609436056645758 6004714561091624186 6984689125382252123 1541475476275906973 11504001729702763953 13518007063754256619 18094556977955830121 121902458234514488 2986355414015495782 2604586935644773737 10977501255745379327 2762187239578091211 13449729647664456413 4801854851700250860 6043192724486844039 11930409628857819325 5638024313110852949 9123143783904145569 11958353124378360358 11174199597710272595 15272146997515104781 7436523404023422834 7271129246346267147 17715975210948049455 1743036864800680125 5057087039791816302 2467848038724327257 3353152146595495993 16104789455856639242 963738964540396853 3824652431631324887 18252613318112773659 6011002231362152270 94919885630217291 6233740586830215461 15297258567959235352 783235222384127672 16902139958793274318 3163291571739493448 17031322869170951463 6346384314013950009 13432041248638504645 6289900397639698212 14682895916929621621 2020019302109380851 3330616480201930816 12628270248593500760 10751084926620129784 200
next_genome_id: 10000
next_species_id: 17
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 10, 16], [3, 12, 20], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 5, 8], [1, 5, 11], [2, 5, 9], [2, 6, 7], [3, 5, 10], [3, 6, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0325607640547863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4335511729145549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45725342361963717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2201392492944383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.187129185829246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.022575569902004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.827951972742661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6178652392187387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.209440145978691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950494877748155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.862304451469584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2370126057545054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.02610759227076, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.991570700631332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6012766935758764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5288715396287758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3080464535197793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9611529492136511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387886391325374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6238516285534159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6088986067866842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0325607640547863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0086526135661888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092537561241779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4332115257387101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2868833866615913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29743269141603634, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8151295990704672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09183412222524434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2846707758880958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950494877748155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9739852797403026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47111561376397465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.161536053526092, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38381209479380307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0325607640547863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7455860045110616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8946223604784356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8513388775331446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7569863006273696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8906924710382067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.187057034340636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9781751497571163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39536870244365113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7671567650784101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1050537266413214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7013692760621416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.189901133716659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6756021709105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4574828231174415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8480718393700273, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.500829068043388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.51280367627259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8117518625816518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8848482643636659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08816913645662017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9170589662600055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5493514740123908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.974084519092811, enabled: true}
  - id: 9909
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
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19980574548211932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0991491166415481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9867124389742983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6865390224192067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7746878505496935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.468524711721635, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.691388024122918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.266142878938502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8117518625816518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1707490210746025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6840263941342696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7103483716791898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.107994605652882, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.646374387240921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7455860045110616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043837546534806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7569863006273696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6287223315687633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.04259522666201, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8151295990704672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0646625249854307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8268851573180441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8919541847639518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9739852797403026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7794742852012373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.227058485906393, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8151295990704672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19222623658421023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9739852797403026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.523270473499709, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6948855029594294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07132921764668732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20205679140830668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.825463166891699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19980574548211932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9867124389742983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6865390224192067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0115171941120336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.649448881906013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1123902641073258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2144399350529635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5937583940278195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7633822002986506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21122134627377176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3668560690604363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8886063544508213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5998284546777639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6411234634563963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.614182909609267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.185797258344733, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.029942182324064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38874106955040694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6756021709105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.670299519302195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3351567353664606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7682400500994891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26424892886446727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0423837498906883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.248633942547134, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7120015607855603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.256849054688807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.027961269353757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950494877748155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9739852797403026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0438280225855947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6189305055791197, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6628153232503016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9321467399234539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7089535726071784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0376599518383438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12545349744043033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.330786015522179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7398457416775157, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7738615591962845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.215105990740457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8764893154166418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8268851573180441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7207341525274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.189901133716659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6756021709105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9781751497571163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39536870244365113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3953730256606771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7207341525274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07921435913239888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0855445206770593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.386480393855023, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7418020699083931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.889819076596927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2397098401989911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5604982801890406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0952434938345268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.908977049959952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6857631508490494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8577334737608218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4831362359636129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.442047497775328, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.334680255154951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8117518625816518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.082215493780192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27339436400939876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7844545023600376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6716521041112042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0325607640547863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7455860045110616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0952745397858776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.095759927845401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7569863006273696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044455191333557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4452763315936519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8848482643636659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.917153141680139, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.1281921999218545, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4178768501398983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.325800920991529, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9867124389742983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.876008321990045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7981191729648944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47111561376397465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0115171941120336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.227058485906393, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6178652392187387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0646625249854307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950494877748155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8513388775331446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6178234120640747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.02610759227076, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2187426173974987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6631559950613796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7089535726071784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.127016342043486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07410865394638516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3966498521728399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7398457416775157, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.437470417603387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6808783138731493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7129638813302794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.008940604967651034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.534624747458029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6134185715747733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19980574548211932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0848725226888392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6411234634563963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.6530316507954455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2397098401989911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3757651348117075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0435044573043704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6371196889018007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9649783345204686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6012604837282858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.528484528993949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.459382155251781, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0616692353139656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8675736229848854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4517418353361516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.533624235771117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3110832979889873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4207339530594505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6012766935758764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13422453102723086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.7542065362415356, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3902430543444073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.133093698021317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1269453389535518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.722689347159612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8898804171995338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.867512886929947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.889819076596927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7455860045110616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1199280074391558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8513388775331446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6371196889018007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3902430543444073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.823117296912434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3080464535197793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9675019155989156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9933785427330624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.29093521271723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8117518625816518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4512218270810573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8848482643636659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.091451810950018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3347380750408417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.145959943215328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.588144133623237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8934969218180236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8919541847639518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1080657443519244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1536547848192362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0006377929258803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7455860045110616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37950616340443744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8513388775331446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7569863006273696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.195139193404225, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9119174520066364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1269453389535518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0061320050440137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6840263941342696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.317410526823691, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.670299519302195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6135223707698474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15255973407686252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8249270237981504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.227187269165078, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.172871174542136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6435798993506014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5372877746817044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8571887899168833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8249270237981504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.227187269165078, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17506946671372503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7245461628085277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5792700260522086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7168773523047051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5205469904279707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.763301043950017, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2397098401989911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3757651348117075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6225262661777222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6371196889018007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9649783345204686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.570079332050106, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26559718113665653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1183447756297131, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6865390224192067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0115171941120336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02919168846407061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4128764491095631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6478960845144934, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2228632710796872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26964408054608513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9339772435916365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1536547848192362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16301329625934868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9491143026152917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.33502015245559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22493692221094896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8389002676899282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7175125958302593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7247619538651724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7845944740964801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8919541847639518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1080657443519244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1536547848192362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.172945713465917, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19980574548211932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9867124389742983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5228805265190786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.599468145188059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3873944241240364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5819882742739853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7207341525274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8178316563870194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.411931849821536, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6786532804363308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4504366185668564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2882213175636497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3425519207176555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8638575349731137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.059313261348159, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.00252808744378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0590037343179506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3712292790528884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.5872068342531085, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3294894567556897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.013884627790059, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3902430543444073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3873944241240364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0857010871120145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8268851573180441, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29127265637534394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1080657443519244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1536547848192362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.774538296853209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.148289545506695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4702321221050006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.670571791453252, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.670299519302195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9781751497571163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8593454298745424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3080464535197793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5954451724726796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6756021709105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8749034876695736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.937087200203744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12663141336005423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.249340199201839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1662550156284868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25018717043334593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9246750577791858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3560882433043076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40807621465045424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.004525729194619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9803575407028666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18674748220618165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7474578796070636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2120445429360465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3081397782807138, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4062381827484054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.497002680172464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4053781698140813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0251150481639435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6411234634563963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7398457416775157, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.311202305571325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7455860045110616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8848482643636659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8543279903895973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4905737150708247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0681122510450627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.39071343442866, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6645389175896933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9321467399234539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7474578796070636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5159340103098997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2024742192690017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3374145508865548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45165699398118997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4794055603195488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.354852495942408, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2006160543395583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7044749766964544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.396568118835139, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0582499308864273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5954451724726796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.334680255154951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8117518625816518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7639398614108226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7971882423986979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5493514740123908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6650669082825513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.306867939000806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39536870244365113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9321467399234539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9803575407028666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7474578796070636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3347380750408417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.187057034340636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9781751497571163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2306214688325805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9321289377671904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.250317913711872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6756021709105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.7828182400256445, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.947317624872501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5585539353649152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.76140540302362, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5761016748963306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4026944414516368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4730885369084961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0049383724319956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9976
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
      - {innovation: 0, source: 0, target: 5, weight: 1.4491554341877644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6435798993506014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1269453389535518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.412580227010026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2629240918795421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.115036649952408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5079122830332776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3094023383511797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40544634425940784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8894474105094352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4491554341877644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6435798993506014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5520954888219018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1669410822985737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.104589769284173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.168324503705995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.227187269165078, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4123444447857434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7656219005246634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950494877748155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7536473172150053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.02610759227076, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8595057954764755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.889819076596927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991354890211343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3757651348117075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7616551750525167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9649783345204686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.670571791453252, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.886584626547332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2531490781003396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8659627536703347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7089535726071784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7368827123333965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8988985625775314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1855341985106835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.945719221611369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7621467421389134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.708186019477814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.825219498261431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5337475341085338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.57286345817162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7231653267732587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.108995832721174, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.503236046143437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0138439752557766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9432415225681527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9519276060406785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.611760675211077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1857716559775464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.670571791453252, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8237293111179398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.437938522763837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0646625249854307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04970526146208676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6565315660012516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7569863006273696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.02610759227076, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.147537171289718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.41558418008762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03196530865598424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.029583220728687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3757651348117075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0435044573043704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8336181332646972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0359545539903188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.377310109721771, enabled: true}
  - id: 9986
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
      - {innovation: 0, source: 0, target: 5, weight: -0.28492309936677285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.520039083155388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9985327265252603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950494877748155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9739852797403026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8249270237981504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.485377717837666, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5491459214210366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.805655286653595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3124508780646562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9321467399234539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3425519207176555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1282602143277853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9533102640672937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6716521041112042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.054377850451508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1269453389535518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9803575407028666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.636911510123854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0682260660927313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.422921053811222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3110832979889873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.358334475759634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3873944241240364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0857010871120145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3425519207176555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9098259849192252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7103483716791898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.688336823176349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6716521041112042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.523270473499709, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.627856154794824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.334680255154951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8117518625816518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7699570436674854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2182837943212579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6840263941342696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.693538170427593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7971882423986979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1830226237592578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060794210625917, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7134918872449068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.334680255154951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9623354951202991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8848482643636659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6840263941342696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9170589662600055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7971882423986979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5493514740123908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.31803658282146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126554806294035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8643806593417165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0727957890283655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5412007023779711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5954451724726796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3131154339656435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031031918198945796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.528429878493439, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.827951972742661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6178652392187387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.464917008717824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.863068151493267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2537245397842791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1055500382450947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.159361619271536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2370126057545054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5317901063808232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.343329349096745, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6178652392187387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0646625249854307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0825505858721949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3757651348117075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0435044573043704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6371196889018007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4123166922879946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.248059785019715, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7656877969636258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.569962009359709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39536870244365113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.086972811942348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5819882742739853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7207341525274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.189901133716659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8249270237981504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0967369316775328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.227187269165078, enabled: true}
  - id: 9996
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
      - {innovation: 0, source: 0, target: 5, weight: 4.216062568371127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.615018579571556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9534220750178299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1744209031431245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2047730083322865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7883480661638503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6865390224192067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5451592139673158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.30924113011896, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.354309114030518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4989122762906146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19980574548211932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8880305434657021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5477388622353561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8679432846890492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7569863006273696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9164157538045359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6279846548003425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.964795658442756, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.883955348496309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.995062755542932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9737841140536889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3674638261560066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.004321379351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1476250986189354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.660209444129539, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0921012632249048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.903153952047353, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3873944241240364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0857010871120145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3425519207176555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49073374403698533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8813265685803002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.257170235914583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4499139950985842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.581525245962629, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 13
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9852
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8241328372892478, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.334680255154951, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.2915378790319862, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.378499507545386, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.4630537062795974, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7888303453606916, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9170589662600055, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7971882423986979, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.06448442597991089, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.215064898897278, enabled: true}
  - id: 16
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9965]
    representative:
      id: 9965
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.436643376357389, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4466741299154315, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.40807621465045424, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.004525729194619, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9803575407028666, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.18674748220618165, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9016265346122347, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7474578796070636, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.2120445429360465, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3081397782807138, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1343
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22584129110904705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8526286167077693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24805940804822146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758544837829232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4723500741529717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34954512914472946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28707145231447395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.635641190579717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2656632569041293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1724693972994862, enabled: true}
history:
  - [0, 0.03733964844288183, 0.00037343567706376755, 0.0037152441818626945, 0, 95, 1, 6, 10, 0]
  - [1, 0.03733964844288183, 0.0003766974163056648, 0.0037150615083077366, 0, 100, 1, 6, 10, 0]
  - [2, 0.5434197621139265, 0.007518544618661661, 0.05654997368603064, 0, 206, 1, 6, 10, 0]
  - [3, 0.5434197621139265, 0.005781457803659063, 0.05414452987594205, 0, 300, 1, 6, 10, 0]
  - [4, 2.800225004386381, 0.041559388171045326, 0.29287474468351216, 0, 488, 1, 6, 10, 0]
  - [5, 2.800225004386381, 0.04524675187423347, 0.2912071485381407, 0, 500, 1, 6, 10, 0]
  - [6, 2.800225004386381, 0.030892833391264123, 0.2791703037020326, 0, 600, 1, 6, 10, 0]
  - [7, 6.8151166183252565, 0.17276848613613066, 0.8067673852018672, 0, 741, 1, 6, 10, 0]
  - [8, 6.8151166183252565, 0.18973307421085536, 0.849802375409365, 0, 800, 1, 6, 10, 0]
  - [9, 6.8151166183252565, 0.17515158782095175, 0.8654766390155086, 0, 900, 1, 6, 10, 0]
  - [10, 6.8151166183252565, 0.2485230435072115, 1.0771019715951897, 0, 1000, 1, 6, 10.01, 0.01]
  - [11, 6.8151166183252565, 0.16994116939945705, 0.7736604591128015, 0, 1100, 1, 6, 10, 0]
  - [12, 6.8151166183252565, 0.24783552561621863, 1.0019507640940248, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.5093367610091962, 1.6530444546474763, 0, 1343, 1, 6, 10, 0]
  - [14, 10, 0.4702613606804025, 1.6455675917679413, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.34679688554669524, 1.4554574191220442, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.4765328268406228, 1.3267714013971066, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.7055801285476297, 1.5599845948901363, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.8228850357364064, 1.8127094303045976, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.7705581698043725, 1.597524813412649, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 1.145928660740784, 1.9907395330428832, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 1.0696293839224251, 2.3033070255846666, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.5561441606045978, 1.3607243386207148, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.9637419999585245, 1.769315963915796, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 1.1281312971954303, 2.129751609876585, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 1.115123611835203, 2.0311499323563664, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 1.5813594981458237, 2.850226462820212, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 1.1091207204289604, 2.3528899724266514, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 1.4971839410393328, 2.5632569116090416, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 1.810483433621186, 2.674371683015042, 0, 2900, 1, 6, 10.02, 0.02]
  - [30, 10, 0.9184383174001347, 1.9466534261742328, 0, 3000, 1, 6, 10.01, 0.01]
  - [31, 10, 1.811508587390796, 2.863825522243524, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 2.0991473871557784, 3.179463035102861, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 1.435915808712229, 2.4960988788382927, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 1.3539346362971787, 2.6892491635899423, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 1.5775867725778971, 2.6505937690533528, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 1.725264544236963, 2.814060633373708, 0, 3600, 3, 6, 10, 0]
  - [37, 10, 1.977594109717941, 3.0225067636469802, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 2.0454218828738426, 2.9757249495147597, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 2.2148257678394017, 3.1906854225286403, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.2617999314504456, 2.523130382758752, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 0.6006009906841776, 1.490150502058069, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 1.0694026164910673, 2.021286257790026, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 1.7793316494485532, 2.5881609089644964, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 2.1223803087711106, 2.8299119449941896, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.1782953865235894, 2.3224224142384178, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 1.583317037999526, 2.5222522069325555, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.9034873962495462, 2.8591433334157714, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.6207242763555525, 2.743260601639203, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.6682014470064077, 2.6078134173174474, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 1.047706939374199, 1.9353882391961763, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.3435290218112255, 2.1320366092174785, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 1.9178297172951724, 2.841690309240209, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.582419538698352, 2.7414031849069613, 0, 5300, 2, 6, 10, 0]
  - [54, 10, 1.5557133066387785, 2.594277484096459, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 1.614924927037325, 2.9745834878957296, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.2657053079394773, 2.3861264298607714, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.025309126334379, 2.9800120951391986, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 1.5689587277121206, 2.8605534416130767, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 2.381590806423352, 3.2834789880126416, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 1.833949642090504, 3.1428800540738355, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 2.486321089675319, 3.5771016229078856, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 2.1813514329162884, 3.301301779822043, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 1.9581004628508882, 3.1683509305545567, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 1.890904313291733, 3.2712808262728195, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 1.8609602503159937, 3.041117423361655, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.377400445696228, 3.52960574761461, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 2.191575831472433, 3.3858684871259572, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 2.7479833824051916, 3.5687246001981334, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.486166521435227, 3.5012584137289506, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 2.7785172951436987, 3.82186032829366, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 1.551751978490198, 3.058843143227145, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.9218283446224607, 3.4653741917586944, 0, 7200, 2, 6, 10.01, 0.01]
  - [73, 10, 1.925587076487349, 2.901543565773064, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 1.262471645017386, 2.558023033119693, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 1.010427698385602, 2.4476366887000904, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 1.787953296157315, 3.095730240096053, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 1.2131922446784207, 2.7833689012888954, 0, 7700, 2, 6, 10.01, 0.01]
  - [78, 10, 1.726167941251038, 3.010225947069657, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 2.8010915530962426, 3.8018133159249468, 0, 7900, 2, 6, 10.01, 0.01]
  - [80, 10, 2.326284470903447, 3.487891646392263, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 2.6189229860216825, 3.760022098892884, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 2.095286024757737, 3.5261556474259788, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 1.8252893031769672, 3.3393379182338165, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 2.347405036926707, 3.5112371338334314, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 2.156599673456571, 3.4352734639954727, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 2.545678786116178, 3.3901698762582693, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 2.2818576574013743, 3.2868156032997216, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 1.5953050530030213, 3.083663919982307, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 1.6481623363210962, 2.82428794281812, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.548789396168733, 2.9181724867580807, 0, 9000, 1, 6, 10.01, 0.01]
  - [91, 10, 2.098378744854394, 3.09600688233413, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.7485192084327976, 2.9110449381173464, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.3925408921473195, 3.4056423111801015, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 2.3060936712774462, 3.411887993957516, 0, 9400, 1, 6, 10.01, 0.01]
  - [95, 10, 2.4928420440333308, 3.4474825811960166, 0, 9500, 1, 6, 10.01, 0.01]
  - [96, 10, 2.114495653261415, 3.327266468425749, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 2.5127413648345356, 3.767626320231812, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 2.0669122644552873, 3.4363946530956704, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 7875867e3010e524
