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

rng: 11248432852896591570 7302341798054165583 13482846680264422463 9555588138646275839 8668359771596153516 5258651976832611627 9943392432054280778 7819097661953680705 8681340174005358260 13108350879466423141 10147007805393333170 9647210328533698080 3053182347012642053 15502184153438946788 13223527177483149003 6515954747255724205 5208194367024883671 984442780378682656 16059815304146826674 12825758589776043045 8026213664670038109 8346244894085428014 8550264621979971890 12876622452058332196 160649959144306816 322522002880439085 5803607816057962278 3898957452345599957 17951700342250003473 10513639885958577000 15574710369227387221 4066223945077139420 5919093080798257874 15073347057181961321 16659653388020096562 5529800363668099567 14849056455074865292 1287615766810764833 1055241448279084831 3033838217019134657 2520145473275175886 12034627201994923776 5775617458079659979 5486382248069227396 5875878515253232429 2503122644218448802 16280911138969956414 16557389970742881834 15505388090006223857 4612833696511513486 16966104469199413874 1891562171835113835 14303774526080956528 11002060269076085989 4025891531995959648 12789239152207078691 5388301286723535958 8687623805123958057 7453739167266561835 13832052383042636063 16057540458484126905 7583328634367343375 7040124296009209561 8131868848565874271 15081395133173123731 16875871157553205143 1362651858268554734 16800162297048360066 14654046370089105719 14071862688429097816 16662488824593613454 6449487365106423856 6459451670845733245 18294180808570963916 8795916786086457018 15303610683968688010 10352777215858445536 7145329486073771125 15592906979337735344 16129622645904537476 6386291322983323180 522174222713576961 5060663060451254478 6573714048993972468 18250394363405028166 6365671496687001155 13731447426973374748 10424034940473204575 15791977166780950671 2682895023267613744 10672556839347123284 411235349528821104 4706857353590116125 11587469833744672161 17056361612575382044 12193705073968650416 16254262051638810452 9224208281544709272 4344780418731914020 16328768874686197636 17813239364318595781 15747325169777375730 11753575880647466572 12681321263569892745 690694016284579447 12075417392034275097 119302922672040972 3734820282854369997 10102218867519807595 2106783454774818885 4053032238552737269 14812109870963266938 7320211094550734660 8678883523672377508 8276519004074485738 269364214241421061 5797719606260217195 12021051834885411340 10279559085598528537 5204835582637322098 8629172105429898584 7426591407937745660 4904578905549164886 9756089297644598111 16992043898485194288 5472695272573275428 8367422758881029195 4547032260667564428 11960269845728518658 14981985241160914228 3040845932592070768 2775801961763214042 15424953261754864687 5480750526969636608 9667252251282811152 15072467821243834132 17058536737437381603 6259157327662285434 13009163518108640582 12551033454282070243 17923855237494884009 109832688604416128 3085013705799342283 9281475054964172961 1440870631592389439 15989093280851114643 10504766682782103969 12632594280576720081 13389412394880569 1283915886789763377 13187164824033111229 15885515545097201537 9243184866816343491 7729599711953225651 10426624778423434246 8931582465736163033 15848539118095702247 15160474081233866905 12942872942048653102 15167133726683412303 7709181437369496196 2542209463952883319 13660392213241067140 16175874835885352610 8661299634138546116 11286654858558228207 3444044140841790765 12677191313905236313 5127340490070393551 9453710741823705491 8120436153874708930 8149111807206598263 2921530010282435084 2424616306351687756 3598132617053982424 11868222386571592246 17666392988524163248 14133014935217830813 11340598948115621362 13400686773824090274 8053780966571637467 13317690251616294159 7042554976068743874 6318788324747211079 7763829473112653608 16363993856257677782 16461065010736629496 6916911390598629769 16181711181050408782 497488850682092163 6155242451103403476 9357534059488807963 15614617807374454318 7906273728001524630 4104806214026164520 8851588591086381263 3775648972404609323 14348604451196582766 7841678116473726134 17984683197848471023 9724276239024590942 7114202547080127689 10960487065003183248 8982352352727300516 17976652430233283353 2853063161501194201 721633485013078155 7703553624080455093 9526684018098242058 18218353369187066323 4735518626315363255 8607053025806756072 6609283609486044775 17013637020404519416 1681570751517833719 12031730679597989251 10997480793089470117 13661301458228442806 11129427274911638108 18289678439417070495 4039806738721074886 14775591960727234837 1788165790968987359 18113410730211200808 18322499367524515002 6591355539674260638 6618375328825126943 12787461756600367731 2580559035234140556 9863469073232853195 17987439104365121192 6928576865475189573 7144101011884331567 9018058359026569049 864818592865817926 248959379079297064 3943590379491140996 6019853357621048822 7291127801453287609 1882778134956300864 7244514075238472964 18115389543894362338 2088754909216149799 2934736204955874822 14267124294360412313 3831098871049688196 15184119143413521272 15409196032824213422 5618385321684010679 870299332759497791 15809890406642519087 4314096267091039039 16121497271674083469 2468543087767620639 15437084604006899123 9778768302833062630 12165095438274561914 5766178381529635889 2331131999784434554 5842507245268355492 5487508946308215246 5285403136086836544 11956407028380910443 17600856737176908487 18368452550976853760 8664108747650255998 1850751122687730228 15110823361948701580 9674169974043279367 10651032526844881331 11262985431164735415 4085678629952844203 16277938670878693729 3265772040760935315 15318508140000421307 12857958569328926494 5910957068100799461 3638897348279801597 12140349120437347964 5633386601952606134 17006622947306685390 11631313775838857101 8011657377191372466 6908343998638810960 1434704010586400966 17214593332337540113 14497332342917575119 14731807974534315872 8290625187445087321 15623379452309566255 6102610245530094905 14446813739791992424 4669282612474661822 1252540598218968711 2762704224354666619 8799479740168278829 3161976904197440505 13147961641911801453 15693555288064247856 3844287036644540422 17755180827851457507 13001679648775207526 15446172374707456828 3305245110571715782 8021515790247674649 7687185816095949629 14237311764371788481 11715317496275277613 12752135955849178965 4639568285543357839 15192699611271566687 193491325139659184 150
next_genome_id: 10100
next_species_id: 125
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 6, 23], [11, 7, 25], [12, 7, 27], [13, 6, 29]]
  splits: [[0, 7, 11], [1, 6, 10], [1, 7, 9], [3, 6, 13], [3, 7, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.50609427707456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29189983875975467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051457559656406415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3150012637698161, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42077308760991805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.680862517347072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.42750186094724174, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4476038509362271, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4484157408230314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22187325925805546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.10984960649574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42077308760991805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34347621701228176, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6157639188032706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9016376470827535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3553970782364422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7109168237592782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33117455994791506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7753074027742837, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42077308760991805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.699270025480353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01485004449327243, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.062108215784620446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.097007444143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35562540784041147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0819550514640002, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06801303003981352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8667733334189447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5574892670545722, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0663747970101105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6787106461978725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5559989677386532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5579823734666925, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8909817504768266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4455679186018324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3095344689127655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6042979522255949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4533693074701991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.690611072419893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14078944713624997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3092380841002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2275592422439572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.670288649612262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07211935331989577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.935819855145704, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9016376470827535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0912976272983064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22459792118012106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32148693397558886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5645686568712562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5206230804920795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.64696504513477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09592345393294752, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.655989001007202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8909817504768266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.815072278213637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6807696946113198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8482251205210869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4533693074701991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1994343731849915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4884058726547698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.806055327401809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19935315905007706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6093847442010144, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09348788054096613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6345268062904024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.81527700531703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2364682547878516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6719077043576156, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.142070661136803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07166365426876664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3999953565783734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051457559656406415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2815089865226286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5881601672529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42077308760991805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.343545392720236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5933196140564632, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09842493110582716, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7177560816924969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4957004215978261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.444377159701613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057091178317036584, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8482251205210869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4533693074701991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.442839696337634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0557776154217762, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42077308760991805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20861848815814435, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10596539395124582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9143524087606563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23128233093114584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2978623733952016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4880225371245304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5645686568712562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5061737769091985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05361562528875441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3524907378829907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4003732388032253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9029410797224309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.444377159701613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3641935654869006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8482251205210869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17902463211678832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05361562528875441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4985969104120885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9016376470827535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4406973377419334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0362620906939406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06961467585135683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.64696504513477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5743756770234034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5592621359285506, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3320629677071536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7637094816841503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1317376453181982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24127524737973122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5645686568712562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5206230804920795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.64696504513477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05361562528875441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4341458711689846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.15165037865211, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5162111051782207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5336290620931556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1559206339897647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5693303518591093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14789190319522483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5146031424441254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8146536383875351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5671167371243766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0806182256876075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051457559656406415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3150012637698161, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.655989001007202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4238601567867852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9016376470827535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.097007444143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3399047107310823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3095344689127655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06801303003981352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3481929477760994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.64696504513477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0663747970101105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8481467433097286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6787106461978725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5772814576235428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5579823734666925, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3003859669858955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4509001632481227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285687889249564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12770274590116082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6144044191262765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45266611871786877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11286127626362186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5914751163917777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9016376470827535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11803739105191055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11366062848520742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5206230804920795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.64696504513477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7536426696463924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.239091909492824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15294203492294628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37885478678782913, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6157639188032706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8909817504768266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8061463040159653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.444377159701613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6807696946113198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33117455994791506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3400076173143539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5206230804920795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14397265464489956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1045337458876268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7903314390296694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10257290911247859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1765263851112872, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.062108215784620446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8909817504768266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.444377159701613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6807696946113198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09520993624296202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6042979522255949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06801303003981352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6014531605119948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9328574811587185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0663747970101105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3000391048771453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5217040197482741, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3320629677071536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7177560816924969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051457559656406415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3150012637698161, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05361562528875441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42077308760991805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0169192364800805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7177560816924969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8839618329673122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19632559401715272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8628075316427433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4533693074701991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7234950020537164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.128727077672902, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6157639188032706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.062108215784620446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.097007444143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6814858330739608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.317127324483121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05977134590090924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33117455994791506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06801303003981352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4580718446279599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2748538413064339, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.699375830078367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21888915280323173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6787106461978725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6157639188032706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5922554731025962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17750603697309295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04002716331464662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42077308760991805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10257290911247859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7647004179562729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.623635084663876, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0318123557339587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.444377159701613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6807696946113198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093029742375493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8482251205210869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4533693074701991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16380956625730025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.184120646713463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5466901693537985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0663747970101105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6787106461978725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48043326071216497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6807696946113198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03441530665069302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8018926088956326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06801303003981352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6014531605119948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6770493085505289, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5995707762544757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10387695400067731, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3320629677071536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3187948832856684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7540002961487173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20760972771083952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9678228340396035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5645686568712562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8368887525626587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4813401677006044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05361562528875441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.655989001007202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17086496175311494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5843612999721858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.062108215784620446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.097007444143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4900259222126141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6042979522255949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1757830911221532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0663747970101105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6591415852699337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6128179682507031, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3320629677071536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7046811946882028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7435012779776923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3134231319070726, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.924378471108991, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5756071571415762, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9563456378117801, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21593438027329315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19102955290896606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1118401243914087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080543781216893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21094516367175675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0958390387999784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33117455994791506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.64696504513477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7536426696463924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4517709051340172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10257290911247859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7869644332285075, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6157639188032706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7066706757698129, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7422124304610549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.049518627287762684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7536426696463924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10257290911247859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35400903624173463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6443706988610998, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.580227885654802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9016376470827535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20750841549736648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32041416475026113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33117455994791506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3021441502253617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4446838875233573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8128416107778383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.64696504513477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7536426696463924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2130694325648084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10257290911247859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3700053485403538, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2111614885993048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3320629677071536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5172921762593605, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0670501171912024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5804615109191936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9678228340396035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6042979522255949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.790457407104912, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05361562528875441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12182568431380991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6787106461978725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3432984987729908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4825033618107475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7701537139514826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7323410284427411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2670239751355081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5477910209619676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6946041280669442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4650484783742328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6786520330969257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3482346422799925, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27473000471541253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09796700205706799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8355440153376132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8622461733303849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3494421655453215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0934985673988278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7799182877338634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6414795538471463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.30352881380556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14486263943128913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9816711781348546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7623028090766509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4929438115028013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4311781837476674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09253619843402228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854515577595837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6238293135465438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25207095441492106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8456399206759575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.540825097025248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8074502280466772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9816711781348546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31447103018144373, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8467201641794461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36996202948723833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7512778538981739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3914792428393816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5468494518514064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.499104352799673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0922276102262238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.765014419683414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13707978438970086, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.941265220624815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5780445933582702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0391567876813128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9997635980231178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36996202948723833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9547173045705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37015435822354614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.765014419683414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43553153719007986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7161077491499818, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8015856928928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7442348333032665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4929438115028013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4311781837476674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854515577595837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6238293135465438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6340344613147291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4411811561964025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25207095441492106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3933729588250552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8074502280466772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9816711781348546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2942201461312345, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35915816320349203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8418545856072759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5275746049570085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36996202948723833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5766256708440596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.594472553329136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.087755449714185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.739378098138414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37015435822354614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.765014419683414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.431899175959837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31728690367299683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.990059005334907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8212945392742891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9076542561221006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5879387199687867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4929438115028013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8564829530272804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854515577595837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6238293135465438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6418465059453689, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20136026986344574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.540825097025248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8074502280466772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9816711781348546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9224127178470362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4825033618107475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36996202948723833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7512778538981739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.594472553329136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.515392810923412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5067984546624675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4650484783742328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.95437760941162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.593166079327503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6685246107604481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7442348333032665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.098678862493414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6704104382054727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610746254620726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3046578708341407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2649578347306716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6299993571366413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25207095441492106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.49754850421417224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0151796020064152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.199903815113216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09058648583930135, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8649404300979779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3906593340647984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6778249476583948, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7512778538981739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5303939159877018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7932240517990163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.597224401474473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0368700937652013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.104414793528463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3209528634511765, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.397343542133655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7442348333032665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4929438115028013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4327695410293217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4311781837476674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3494421655453215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854515577595837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8380840846381913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5432248415944674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09302168238093422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0569140029464172, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6482213296040773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17943589133585092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2683566498865855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.675446436475349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7442348333032665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6889873149830714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36996202948723833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7357539718003411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9614815124568747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7418258260421062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.597224401474473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0368700937652013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17943589133585092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17861948922463144, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7171813558049998, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4825033618107475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7274659658380098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9547173045705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7323410284427411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40159884944013824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4650484783742328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25825441474691435, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7344957194446334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7745146535506477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5120195112140388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393228228902941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14708546716868892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5929439857264895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.772352906609707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4770279432397987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.061915980063544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1941466275755548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9220913839583232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34114290120815394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5822871495472022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.483472478882449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7945864189056826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8842603478586251, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.908513648264593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08163472306537312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.667074582088861, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.669278504492343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1281212521360149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5184129562871661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8565197719571587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.785985711245547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7926008172028904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.944277689078264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.788785407608913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18182667964970234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1976911438250686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.685849192727694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9220913839583232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7921357175941983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5006141010435787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563440517690763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1649881704706164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2499164603362335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8042372972504779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6280762392447024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5496609598567357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6252458855679957, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6674390426436463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7344957194446334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3157606185967334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6741103964647144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0393904501332416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1917274313361504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393228228902941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5599636216750814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14708546716868892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5929439857264895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.772352906609707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4770279432397987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.061915980063544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15399121165076346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5430280444474708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.254261187809009, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8087152494097196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09250432249858864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8467559695902109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5933609044631107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9220913839583232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.20357504786175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5006141010435787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.388953866804456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3997883954532943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1649881704706164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.275246516733325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6025983340816747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7256641888203224, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3836591219624483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.392880116977137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5006141010435787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8206545586326278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.908513648264593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6073493160279413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1976911438250686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2668633698184095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563440517690763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5184129562871661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.445383197622251, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.785985711245547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.49479103465935886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8294309616722383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6025983340816747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4763804259661928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4798232462023035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.721742400336252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3343456497903103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7311331024252978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5184129562871661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.785985711245547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2745210411235397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7280611961767653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3474040484226436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1976911438250686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3687575080856268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.865029442952498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14708546716868892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4929138486451965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.604936491608235, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8441020708859498, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4770279432397987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.417661908776479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8294309616722383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5762824461761428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1976911438250686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8528450684382931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2947361367351164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5006141010435787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.092807738331345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5946062573649566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4991925691922252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8294309616722383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6025983340816747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.761621888546836, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5812105230070601, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49067370593131043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07050566759556065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17741198670463354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9288157710415275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3843252687537779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.649893102112669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29984950905558627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1976911438250686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3191741806448678, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8720135505406676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.54719140285004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8320907112530844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6025983340816747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5120195112140388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7894830507204904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14708546716868892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4201733783391694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1485268550342678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44840042701774074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6457340922572326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31849698734842224, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27393343345047194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1976911438250686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9220913839583232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5006141010435787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48807439390650725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563440517690763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1649881704706164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1850141477749543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2444217720043187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9303538862269126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15093993866890199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5084766810155328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5120195112140388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0585936904141935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393228228902941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2312978882107597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5929439857264895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4770279432397987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.061915980063544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4253616355572376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04656206709070482, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.908513648264593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.023973089689755478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7972737124759597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4905703148870248, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.785985711245547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3473450195274006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8552957788023368, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8741941991169406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16818953663788405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5557170953796402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0451949984632902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3703353454767915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1875609072098985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5919711731538815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895462788887721, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5645740200686098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8880376797860494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9119412256681048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5372264155887208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5184129562871661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.785985711245547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28935529978639846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.701789442076597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16692757775608758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8741941991169406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7541781306977335, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.908513648264593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6127212670626989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5075865875872408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5120195112140388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393228228902941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1729524922802899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5184129562871661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7419797362720346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4770279432397987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.061915980063544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7409689427674109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7958123286419365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7344957194446334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7060778958444724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14708546716868892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20683186428388212, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44401655374738347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.785985711245547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4770279432397987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.061915980063544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3692390408990924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8741941991169406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29411328609357534, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2603718867491733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1976911438250686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0617967045792402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9220913839583232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4456373558539272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563440517690763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1649881704706164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.190240039939856, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8294309616722383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.058689626214118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6025983340816747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9112643660919664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169619790262507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4574676571042653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0579929480922887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8105097849334825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1506988421095796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42740499947074917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09600469366942499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6583117382164252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9190782237602811, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9346765518290927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3781979490811964, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5399712260409288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10150909046163498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2776024945929068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5798466848414936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8051556533411697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.925989704412088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0037557613032895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32434725679521115, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5701404249929821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08801729791483665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5446189600321045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.060283596543165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15628337942435477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47752102382413586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.213019580853464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8284760534522717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5904822910536718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5373618940492624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08892055097000923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.269100162707075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3025604493054511, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5150173962781831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9264061459193239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8702230138195611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8966055587164424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0363901926078691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3928024704542383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6156345235717773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8153438020950053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5862229588720549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7510492870115782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4169714448454005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9057712544325922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1750662607583495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8856419773862576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8087683788684505, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2658157003289592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5012320962993868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7972800262088398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228869536912198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7732828098699727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1223106644707608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7531632858485813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35163175117216994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5208597956816879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29635579198806666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3826490180821747, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6600448524496401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5953070152286847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829462718451436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0370616239377077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.346836918805528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5437960302166487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7588735876440045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.060283596543165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.018835814660275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47752102382413586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.213019580853464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6807584745157844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7709420779129846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297320765543841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6750298534913058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7814487850932448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.269437037264855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1812611629960103, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5276332602307985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23047295778830668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8527635848312998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0579929480922887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5468668593224746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7732828098699727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5862229588720549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6034484088471388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6583117382164252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0796626700771665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5942598878456923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2776024945929068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7179398842703038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228869536912198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8051556533411697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5364940367132773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7732828098699727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0037557613032895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02832149601295153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6775555763390855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1519204403014236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.441286462324614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8194737136228114, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8977166794188478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.072541245743692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7761080591338363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228869536912198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7732828098699727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7531632858485813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29635579198806666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3834393175363822, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6600448524496401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5695543471965985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0166541501109092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0370616239377077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.346836918805528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5437960302166487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20747789387709425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.060283596543165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1072395191049869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47752102382413586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.474147555293578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.729505228803903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297320765543841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18735530503573172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08892055097000923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.269100162707075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3025604493054511, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2465414881140543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016364442007035462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5446189600321045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5139995629083012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8929802147593873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.533233842230763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6321238071196114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9014000320812738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8284760534522717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5904822910536718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5859625107728378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4294297446686524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.998949940301409, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4066350544527182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.909175555746407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8268616393130976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43532166452495286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228869536912198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24500156690373964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7651235948244284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48440431949280593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29635579198806666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6384374256644576, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4360064841197957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.018308147498242278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9339194718375237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016364442007035462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9598822766989407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7655634694270057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6321238071196114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6292230774099429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6604090699641305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5904822910536718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5784656296537771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07274270827707219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169619790262507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829462718451436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0370616239377077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1773456188411835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2528595069592199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7588735876440045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1072395191049869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5194890035323696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5925678490446913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48440431949280593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2821651805969362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18735530503573172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7977315118323924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3025604493054511, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03070818256511032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.252133520304691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.304520471131625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9886473593860502, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7505279206377852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7531632858485813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6731236397282734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.057524036778359905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.086686805357324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850249353094631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3931147102053959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9220392225853775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3063618998814127, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6600448524496401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.546700313276551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0370616239377077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5328744080222478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5437960302166487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4929765574835089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.060283596543165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.925989704412088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5300919278096654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.207921175101716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0037557613032895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18735530503573172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5991834819520816, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.269100162707075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32434725679521115, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6969832949590034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8312289662039393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12305715115102894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.925989704412088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.506925992728731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6604090699641305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.028561476814681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32434725679521115, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169619790262507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.909175555746407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6917788016332735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0579929480922887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4207881129057542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3928024704542383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7732828098699727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0446087964907681, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9014000320812738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6583117382164252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48440431949280593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7335903712345363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7893318399343578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6345123878328124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.018308147498242278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30093270695836505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028168297694274702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4693994283119887, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7510492870115782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.417708203356889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9057712544325922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46428697970463545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8856419773862576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6474238148255465, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016364442007035462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1344605403159247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1684476131879693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9014000320812738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.326702815330112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4294297446686524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19365087621585553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.328933220348273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016364442007035462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5446189600321045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49387349152022875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.547126835976433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.533233842230763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7098122807826104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6321238071196114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9014000320812738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9057712544325922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8284760534522717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5982627081091425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06013142543215891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.690166768359361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6474238148255465, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2882744887657387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.546700313276551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7691559616819311, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0370616239377077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.346836918805528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5437960302166487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5423258337021604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.060283596543165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1072395191049869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14510416343601684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3553927409189206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.729505228803903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40626260490781496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18735530503573172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7670052248273491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.269100162707075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.963216856787828, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8767273463924503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4642298601113355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228869536912198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5558067800618152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.925989704412088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7732828098699727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7531632858485813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1374904516072779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29635579198806666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3834393175363822, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8152039041876629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228869536912198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7370556701749877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7732828098699727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.739267172873628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44739416896696216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7325448860163439, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3033253606899523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29635579198806666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5074866066825579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.072541245743692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.429544693252407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.829845517717268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228869536912198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6388187132486958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6176619358411046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28620296006879875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6198929327013372, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7531632858485813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13078433183407057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29635579198806666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3834393175363822, enabled: true}
species:
  - id: 12
    best_fitness: 10
    last_improved: 40
    created: 11
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10098]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13505426501831552, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8017592475918793, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9200364698638526, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9717455005170058, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24567485826959237, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9799966319073303, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3303281233026292, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3776725906584869, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10093808754061717, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5567946869533646, enabled: true}
  - id: 89
    best_fitness: 10
    last_improved: 92
    created: 76
    members: [10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10057, 10061, 10064]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8220061798059001, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4825033618107475, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9547173045705264, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8115139300635288, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.515392810923412, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0212555253296003, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2684280531841006, enabled: true}
  - id: 116
    best_fitness: 6.657897826308523
    last_improved: 99
    created: 93
    members: [10051, 10052, 10053, 10054, 10055, 10056, 10058, 10059, 10060, 10062, 10063, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.303156281149048, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1431059621004394, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4215076823813837, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.476775692242856, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4453864255329063, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4592354767305778, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.783568109939943, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4253399832121276, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 97
    created: 94
    members: [10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10099]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3408381273115901, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8233534374064287, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3774613400703748, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.18187345554612544, enabled: true}
  - id: 124
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10027]
    representative:
      id: 10027
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.48043326071216497, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6807696946113198, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.03441530665069302, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8018926088956326, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.06801303003981352, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6014531605119948, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6770493085505289, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.5995707762544757, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.10387695400067731, enabled: true}
champion:
  fitness: 10
  generation: 12
  genome:
    id: 1221
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32165349625357825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8583091433433758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9574863606353081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5032367419280916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6114797596234081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043725480788239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2949327209601323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.067894721416036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03788251829947192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1110758358897899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08470025168121453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17794401944799484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.330676455139469, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44648387255774213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8058136332788438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11211366467886934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11089998539505197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8025833310942322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3882041228850037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2993059058768432, enabled: true}
history:
  - [0, 0.5683079051117743, 0.00586868635003688, 0.05653656370977269, 0, 10, 4, 6, 20, 0]
  - [1, 0.9207305155061432, 0.07994366412584694, 0.21239536847359688, 0, 196, 3, 6, 20, 0]
  - [2, 8.000000931143143, 0.2607937555889844, 0.9591174375263425, 0, 201, 1, 6, 20, 0]
  - [3, 8.000000931143143, 0.23842797976233, 0.9301795206392008, 0, 300, 1, 6, 20, 0]
  - [4, 8.678310529941285, 0.5115456206466861, 1.5596139726263658, 0, 405, 1, 6, 20, 0]
  - [5, 8.678310529941285, 0.5131980329176107, 1.467280870359026, 0, 500, 3, 6, 20, 0]
  - [6, 8.678310529941285, 0.7774694746256707, 1.6520596129027814, 0, 600, 3, 6, 20, 0]
  - [7, 8.678310529941285, 0.7363751481728293, 1.6414768824917745, 0, 700, 4, 6, 20, 0]
  - [8, 8.678310529941285, 1.1750871220404293, 2.2967641067451834, 0, 800, 2, 6, 20, 0]
  - [9, 8.678310529941285, 1.2104598545444896, 1.9886730420034608, 0, 900, 2, 6, 20, 0]
  - [10, 8.862499430897762, 1.539810072512064, 2.35328665268791, 0, 1088, 4, 6, 20, 0]
  - [11, 8.862499430897762, 1.3436453158025434, 2.2404257565057497, 0, 1140, 4, 6, 20, 0]
  - [12, 10, 2.095546821486201, 2.7407420495068706, 0, 1221, 7, 6, 20, 0]
  - [13, 10, 2.2114854988837562, 3.2941438945650705, 0, 1304, 8, 6, 20, 0]
  - [14, 10, 1.8920536862950612, 2.861128970947362, 0, 1417, 7, 6, 20, 0]
  - [15, 10, 2.2127958336501026, 3.1472754368041436, 0, 1500, 5, 6, 20, 0]
  - [16, 10, 2.1078273643340015, 2.9732137984541276, 0, 1600, 7, 6, 20.01, 0.01]
  - [17, 10, 1.6051284849872556, 2.7571285769637854, 0, 1700, 6, 6, 20, 0]
  - [18, 10, 2.1254429300511735, 2.9202834751563005, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 2.0714381050098147, 2.973330074018537, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.9357503974049646, 2.8896487737511682, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.6415236052462612, 2.5724114213775473, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 1.7160823222568726, 2.7846647525419335, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 1.7589738859937518, 2.7660556927994393, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 2.142687426048579, 2.850975456020125, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 1.8047834288793856, 2.7217406080632047, 0, 2500, 8, 6, 20, 0]
  - [26, 10, 2.1241307713173, 3.0329527823167144, 0, 2624, 7, 6, 20, 0]
  - [27, 10, 2.3402620878161984, 3.0011660038281933, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 2.197911865881649, 3.059960167607302, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.2142539796047744, 3.2101833655189194, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 1.4238985903108352, 2.24953138722642, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 1.4296461494947017, 2.325968584494203, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 1.9507574281467859, 2.7702969125400836, 0, 3200, 9, 6, 20, 0]
  - [33, 10, 1.8426838786502915, 2.5987161866535557, 0, 3300, 8, 6, 20.01, 0.01]
  - [34, 10, 1.8247474764128655, 2.7124836580542606, 0, 3400, 10, 6, 20, 0]
  - [35, 10, 1.9295752180684342, 2.6308505665145923, 0, 3500, 8, 6, 20, 0]
  - [36, 10, 1.997739184743604, 2.697101213384012, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 1.6511020441509974, 2.506256650969548, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 1.9292115108766748, 2.88340039320767, 0, 3825, 7, 6, 20.01, 0.01]
  - [39, 10, 2.0041130547328128, 2.9319661413672913, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 2.0911145389724037, 3.150089936407795, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 1.6076027640921868, 2.566215055758729, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 1.9462603458643193, 2.8491833998695513, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 2.113330128889252, 2.86929519345036, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 1.911582183617016, 2.8097082177526223, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 1.854855713177862, 2.926339594249442, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.7473753657810476, 2.775177816038363, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 1.939130609255188, 2.9807786676250614, 0, 4700, 5, 6, 20, 0]
  - [48, 10, 1.746137093721539, 2.8822430082740538, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 1.813798446060059, 2.87500323798408, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.923102398595294, 2.815919587145282, 0, 5000, 9, 6, 20, 0]
  - [51, 10, 1.9749781286630657, 2.91385125595031, 0, 5100, 5, 6, 20, 0]
  - [52, 10, 1.8364394303503817, 2.953617374812153, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 2.0008310161848564, 2.950606438391386, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.7885580334380182, 2.7736970039475186, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 1.5323347945482326, 2.426330696678319, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 1.8310282242591884, 2.579670059518305, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 1.9863652597901194, 2.9448548904412784, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 1.8961210284250942, 2.895825081267681, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 2.0037841311527607, 3.060625316141663, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 1.65376917840313, 2.8865361161017984, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 1.6305269174392132, 2.6313239531304693, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 1.789149108646085, 2.5157450441987987, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 2.061811336780094, 2.7331725593974903, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 1.8832494964845268, 2.7552720448351757, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.572765028376672, 2.6134682618414797, 0, 6500, 9, 6, 20, 0]
  - [66, 10, 1.7320833091097925, 2.6101131506669994, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 1.7573301521111524, 2.772206763799702, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 2.0687436202067375, 2.8263575874101345, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.1403130573705256, 2.951791749862454, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 2.172811632207679, 2.928368884174376, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 2.1092147654518, 2.7430206231772516, 0, 7100, 8, 6, 20.01, 0.01]
  - [72, 10, 2.0829201043315013, 2.999380662700374, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.7989843289713057, 2.8931452422219426, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 1.3574186464830946, 2.4898057701638017, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 1.4244346427469574, 2.5419258410423375, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 1.6646174867597976, 2.77348924595286, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.1626688309579385, 2.895418267591928, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 1.8727246491491945, 2.804797564360222, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 2.160857101524459, 3.391887540234344, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 2.5255335702653623, 3.235995482787813, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.046661224328312, 2.726770616193866, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 1.744616585668389, 2.904784670414191, 0, 8200, 5, 6, 20, 0]
  - [83, 10, 1.936851824052274, 2.8322472344802336, 0, 8300, 7, 6, 20.01, 0.01]
  - [84, 10, 1.7584214889117655, 2.6949454202339864, 0, 8400, 5, 6, 20, 0]
  - [85, 10, 2.1801054754017217, 2.704892038946962, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 1.9664335051426383, 2.85875040718084, 0, 8600, 6, 6, 20, 0]
  - [87, 10, 1.7058143333956448, 2.4864566894250024, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.1166927484373774, 2.864486212552863, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 2.021181468311162, 2.8242846199795646, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 1.4753491020951188, 2.4331168352912935, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.6802052334975976, 2.961801175985058, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 1.9449825099038835, 2.9221558335320403, 0, 9200, 5, 6, 20, 0]
  - [93, 10, 1.9376412695773897, 2.9962329214955385, 0, 9300, 5, 6, 20, 0]
  - [94, 10, 1.8252571081338473, 2.661915018641251, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 1.8477328179525725, 2.7142373332868615, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 1.9288206357379807, 2.495819642782663, 0, 9600, 7, 6, 20.01, 0.01]
  - [97, 10, 1.7031900537643483, 2.8424463491968965, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 1.6427092319053735, 2.6149186183464765, 0, 9800, 6, 6, 20, 0]
  - [99, 10, 1.738170403225634, 2.8025668592327446, 0, 9900, 4, 6, 20, 0]
# checksum fnv1a64 888327d1a628f78e
