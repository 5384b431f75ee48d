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

rng: 2814494891164085319 11702138935405476949 16867274994663927963 1808189710030733320 1140342998985316429 17356278088485470130 8702332475588409494 6812291155091660438 16767401130223861931 14264908172329117653 12386005158867448220 10020675845307803615 2835403407918187 1187136038736278795 4103288513666171547 3741879929260945595 6502542106825688499 6401719798646555198 16785481210556310364 16046081116477094631 9045447274629195986 13778754251830312499 4755594155930959583 3444562662558157946 12221199463346398993 15068961297779348656 3419896549647284076 4070933181171818615 17360969359583195380 3750201559936191404 13116788466832036511 8805746690257118648 1402743275052182786 11777095686132161109 10615283649864287107 2424692305814335722 16820844343635185320 4899930212185287420 2941903937889694586 6158352725834457627 11435930357752299108 17820865275559257898 17181885248360018317 11744612292916448713 18411812851276887886 15319703446040934709 3428571275055824390 7641588996706188736 1934330298593764089 2677443312414258930 17075395671281089974 13938819302539397837 12958460845230977719 17551694903772996463 15369971491988284965 13027843804182809241 11022267802943222004 9768419628455482733 10256594344538377551 8872466836633696891 1090426334464050348 15960139469171172808 6088008126688645885 4351641364819594901 9810726264360741112 14898708907944726909 15567320873537550396 12053262955399947166 4217413942037942506 3933933802096551025 5162252402482208311 6119215912862182321 53666797017964617 16482298498017023760 1647526531628295795 3359567364055125687 9246173295469672880 3573365141452713355 5949277189189209499 16117203965592659950 6864192938801096802 18232361106353099365 5277273099030490593 16442633583342551052 6745349766324935601 15414846350051555830 6819861758790788250 4019619343673727171 8777639358977709335 11284249944288890293 17842093480176200412 381501850709158788 16163496899424357060 18357278771909661776 2512634949454147647 2103812137280842355 6452236723582565507 15334313360346772228 4620313914434427458 1859722254758611644 3414142070892453323 16356687294195280773 2442682467007909656 348540658136360074 4136158256093452639 6633980786460521909 17643821824297054558 12793490073634226221 12154720444868621502 6022046154198344296 9168735917567987680 6258457007826403225 11911569146479550425 2005887865763606764 8378880214493572378 16505353941424877217 2688783511939286252 10000051545848151639 14283418425338826383 13919733944125412395 4997352596616583614 3906143648428780206 9802092215822880600 1560216332250260571 12000518427587250977 4128561404071302799 7802075770074446699 4135780229597181588 12971806319542882007 11311103544744815852 3712665865982508702 13215222608991702818 5791764405716012756 13104041847741502052 7600514571955747967 881394625699833945 14569023819332354523 10858835111702994815 15280503268701459073 18081679914807222859 5739191506148138942 12358401837863211209 10392245865032791828 7802232343888091750 3818349536868639606 9515252072451718794 8274714347537649625 3546688323248178588 16255276575762823321 15427804210723194618 17499101434078572532 3618904637077673024 13142489716214868637 16475477177716333008 2401660635913660485 2782046472657358294 2088470394169589141 15072389946725223307 17118205498480203522 1050436467550526217 8715729292646575463 10437755610703447585 17011407453412396181 4417655466516245596 17435017286947685106 4750650309403771296 14648754567500928868 10723402189123873340 14672722541482945633 17928105691825790908 1771207377047567878 11678349774886650201 2998250859203128314 6025632099296271739 17297833035048836263 17945504218858660734 14041064913314647360 10653643201137272895 16261072502735032139 11081113877873073888 16675880173118124494 14631138588524987002 10367598242407706321 8740855738137205965 5630424542457119158 8053493336915045465 12203363583419742195 6234253601215596731 3466793254318357145 13978222090260830797 12231233952180331199 12618080990207944928 13214438670701991464 6921405559109148390 17605791804991898620 16265688739408295533 7946529301844819555 14337818803726857666 7035563688118823254 9369284857368995319 6311768447728107352 15912229561066489857 15712777059808915726 14606841729632115076 2503519632833502242 6587760278703747920 7956308085948400487 10620123011679733271 12259338700959270271 13690948866733922938 1915622659771963009 16775340371749693437 15283398212676143360 2130620324548553830 16673437751963056170 7373518146191363346 10149186315012713357 2285943298932810274 1408309268427960970 3490771330999781978 14478835578893623616 5402774798922901623 8747356620658523949 18389471168758974334 4096448051411059043 15993921655775361684 435164615627211099 17907005024626435573 18356075180167524618 3724960135885357161 18238154046569609378 9625394204300857116 12046272605336130442 8684999551249933259 10781611887718684664 2271156764129146843 16682594734998634886 14987454910341600413 8107576380256917590 13973971088114247007 215713558070080763 4735256262649997115 6107325789752161579 7299656390023614228 4886223222454987625 2940590611535308535 3897423306897481013 3033726738456460475 3592350192724826318 10203370760685826995 4135357826354851733 16807603858317481518 16154313514072224464 5207976061741964881 14964259865344663314 2979719089794875906 6981535255443079301 14792121366403228277 13225163386918262173 6619508223043546888 10342642695016104716 15234453173837825279 16030119132648535365 1665832684898665140 11676777305191796072 14656372299656607790 18094688787993398733 12425149155767036607 7255928800485384374 6256295231313142311 12189280591380753735 11759633288607577752 11314151310498282271 17618257645546220079 18212325508684421307 11295831305592659681 7209384255769405863 10619029363073507229 14498867435670961910 13002972185144113692 5244536560892188456 13928283018628002202 9920109344582231785 6743648123748187932 16747202656737455802 407864127586081772 14955029887459985470 16712187693710990101 8134420574582050221 6123295242327723321 4750372681522971947 7358306253799838365 4450983084102248375 8839751997904041874 8217992381009626885 8608741085039848723 4399114730087715084 2259694391881465513 8897532167150534279 11038926742121246568 6822804784370437119 4911361064432770252 18354988738217397930 2606818799302861452 13592620605276691009 8580721888377201352 18302400389365624714 3024557343261620194 4543517782864626314 13262247475114330671 429755528379203140 13900181058588410396 38
next_genome_id: 10000
next_species_id: 151
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[0, 7, 10], [1, 8, 9], [4, 7, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07968313558406764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9671215942541965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7620756471205734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4685713361733179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03258437498590039, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.7603190205888257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9671215942541965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9335316703872143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07213615996764444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10379434393690982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7936676248961685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4773947939888388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.275411195072517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9671215942541965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9848978094960645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7022648192337355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.044218395511871, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.160342027216954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8342052648780398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5126781980367988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25729935158322764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.43772447970818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.522252616370467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9086460290840526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4578193803588335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.426970472479989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9671215942541965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.072023721877192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.405552514742324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3915925293534641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8272359154468898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6341159729870571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2139183500780695, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40470041886672115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0874988882741905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0255524946124945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7635378504354964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1826711975542616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46244796056386595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26661234236530795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9671215942541965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1808767497173234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0712622622081223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10802553935811093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6956740850277192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9411253802994477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07379788033266621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6738077656459927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1508795438616548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9290464989799092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.25884871254849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028557615662395897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2692808737009915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.54600458895263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4357071774637142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3235687693487244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.25884871254849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1285189959970934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9153446441208811, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4959765105822127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2395839527399033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.658591652711008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4732312010990594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9667438662952565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28917982549961896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4567678295942107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2692808737009915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.54600458895263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2685507354803783, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7322083038247886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5927988646783627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6049764542465013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4794804580470502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2999168700389687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24369225186531562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17041976140496695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028557615662395897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.019704721520033393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8603937650985238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.8700736309731796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4317811594295176, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5173307264937802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7322083038247886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3281045843015615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.029172303088373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03589169152528926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.190675496516798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2395839527399033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028557615662395897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.019704721520033393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35903899075198975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.850017342764082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24709731816011882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7322083038247886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43105220496832597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8638980615595816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2999168700389687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2395839527399033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7923746811847283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.019704721520033393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9361252880973454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.451039047193845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28938134092184126, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5132871352543003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.25884871254849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17855093136158773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24381732617762442, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8584371583593073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2395839527399033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.043625462142943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5775372603604918, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2350530395102714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9361252880973454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5653601146811251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005034185363684718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17855093136158773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37162288194132553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3862866436344403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44487909798423275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5211880738158156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5077066001014308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.567025351560366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6352921389832302, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7322083038247886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6126666163223398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6720331495109693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37950192736178945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.019704721520033393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.451039047193845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7144429269622394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22255315490414962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5515216496058564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27651932554684056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2999168700389687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2395839527399033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1948623951369646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09544895977237125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1706844926414495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6725607611408093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0764900573029833, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30181329754953423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.88776689595667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17855093136158773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22938355534944588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2999168700389687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2395839527399033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.940338686958169, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5775372603604918, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13172480732998437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9361252880973454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.451039047193845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7399671847167941, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7322083038247886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2503162055796753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7777501573284558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0635163005334467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2873348071636703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2999168700389687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7445959986200793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.028557615662395897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9608433325314095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0631246163179644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.451039047193845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6175689176392503, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0481839067091188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6495024345918845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.25884871254849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29592200373226585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17855093136158773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3050952771334989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.412329390701819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1109881942420956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0468195065864925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16169321549201865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8368638015943174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020016380648698595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21162387017265782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.54600458895263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5881236563445993, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.472844651371288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6710923993105748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610325104544007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10742922076282635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.755995138627459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7951865439283394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.837159850720051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35143041288115384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7327819244103906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32025289098385973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9830093808455933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49813651878981025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2327375527925097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9772893245974785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16712944097052962, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4339045391138721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5372845607049546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1376977238145587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7690418073731047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2436405305076317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7783543284934317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.476401233879129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3822130998883597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6807532151602147, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35143041288115384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2483145852797981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5222527874601495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5002086530836871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2436405305076317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6806199434403358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8908318125968393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9772893245974785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1963365779972395, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9341513300548961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1376977238145587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7690418073731047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.298249201165993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29395790953271184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6448846852400139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.587267775792696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0364443672108345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3930586671183485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39224831946958955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.472844651371288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1376977238145587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7690418073731047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5756906359942746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7951865439283394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.837159850720051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35143041288115384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.535362617906729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1376977238145587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7690418073731047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2436405305076317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612317452536824, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0276907831558253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6115993940922246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6807532151602147, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.241661540449316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6710923993105748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2902391900547058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.986088572901314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32615165047844064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7590539847926165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5483950602032022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7951865439283394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.837159850720051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18268101161451808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2116764586205084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -6.049434319329154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17982001620552535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5065659121934775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.526287502558123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.347316919427331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4896904668034061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6987905028831289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.527494953282631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2914499343522432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6231681732733474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25516722138858433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6807532151602147, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8991141754279114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8637369592335173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6710923993105748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610325104544007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10742922076282635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.755995138627459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2679393844225937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7951865439283394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.603279383148917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1710629446956282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38913416458314587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.026826965903280264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610325104544007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10742922076282635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.755995138627459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2877740685635122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2797081231591717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23652336591220857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.08600958015365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25036788928546155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8929612379599834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9495809630566328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12231068749107972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.288620623875772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8908318125968393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.837159850720051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1611883184173215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.425516524049266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.930539855820059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8141341574703598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225644387709641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.472844651371288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6710923993105748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610325104544007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10962997773557409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.755995138627459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0946017847218585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42527790858168024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1466280081254894, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7951865439283394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.837159850720051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.761156718076875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.734133622632312, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25146907376635697, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.042580283238938, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5205083956478105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27678557817153426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.637773681970609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.009720169841746618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4363634457438036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9938364161677373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9990520698814415, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2630355090465475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.717621803248227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6455020378104532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7780818649847034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7405449201180889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7270451391205022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5129835756354377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5896973211309962, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6249500906773283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2630355090465475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5926397053607957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7780818649847034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8956010761933573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.143679167859235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6737584214091864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5129835756354377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5896973211309962, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2630355090465475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18248976952411244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.717621803248227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6455020378104532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7780818649847034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.143679167859235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5080170755889282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5538191618501749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7826206473118033, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1688202786545587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20461607822506012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6002851957224267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28301601160333695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04901881869852362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7880554633820256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6765453968102009, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.011433444490771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8796472553870598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2586881966141101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38329853987890794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3856565978749743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12710497373094945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7294529005735098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38144984351998656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.023349691900095, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03661215970275011, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6053157491603831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12710497373094945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7125072464731984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8948234703390476, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16306891118089184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7149658351014285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36713455081321633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6861525348641158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12710497373094945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7543490391419287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5425323835265514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.25797444601564745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4525126372425776, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17587266603020857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7834097248039312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.52144861943342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6341683155312422, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4710975782845983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1899736875402875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12939017738345782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6105685295104594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2968563509028579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1220735708311391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6381132809612858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6217307634592535, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.750688873752396, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6140643239104515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5848710283849305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7676817736362036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.065609417529181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2765027280066288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37919925446091124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35605881751844415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12710497373094945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9615644152473639, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3929486841516683, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24222105182220766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3133757063158704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09564310921173341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8373997908662592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12710497373094945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816945551579625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.045740340129965, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.631772737444486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7005870289835618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4140643646344111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9679011755850205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7485936269135591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6683730388433546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.069914950650403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0153028682069603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6047658648660814, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.407021862939101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5844282771036942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3550033559471899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3421914309052558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6955973327640033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.973173429494467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32457777199671456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8904174907090516, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2747069953634447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.056339746010075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6331991176989982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32570313559207476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5110799125370229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2831295606207664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.42780783294344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5254702052907247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.509790684302129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34788340015772834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5842786159475002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22782957342197496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12710497373094945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.384663985344506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.018836169971354066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4804550287951885, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3502342390561217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1558961043779488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.756747948070624, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7158683361522526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2720857266507715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10718279939121672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12167108626865852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8557922480068758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12710497373094945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18468749796848138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1771377334470867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3198906956982477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11344653556107506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5993596687441632, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5602437168729695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2379293412493662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3012989949097393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2661434135775664, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11721833218895503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7873872669003308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.0800696675775905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7322067558370786, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1032286734698717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0776829846962142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21567183985380567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8783781674019208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5700908806433138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12743660551240776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06140905178918454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13391977690540513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.580420302221276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.861544359216414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2523973969885123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.739091190616761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1032286734698717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3507595300102446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9529300168998036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.742167540389965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.047033447475977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3724684197222753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7096015007397933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5007701227356931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06140905178918454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.572860066024792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.739091190616761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03748160537744283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2773076083826316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6124160046896041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7259071155460298, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7153653740461585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7617824114132214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2490553880781903, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1032286734698717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6420101528349291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1543045332474446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22608792042027828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1080951857533867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29835357915760474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5007701227356931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06140905178918454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.1512541347314365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2613074195665164, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5397033377722397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3724684197222753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4478023150578872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6696299428646388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1732587582820653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9386930598807355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06140905178918454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4361852962228125, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28811661916027725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7832953493660313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.870319742203025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0851321825381444, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5480438427140195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8405300025759358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5783546212934159, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.370332861210868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.554055936498174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9122735244020168, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6492575126456515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12037165843118004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18901147358214543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6546053047788547, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1964320930350162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420938471448138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3760060396499641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1480969922484625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4299767786947666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43525686814265685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12833817110654971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.923649710782423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8092820583988328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5281728884620187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.773581891273196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446634786458878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2898968477024904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5402513071737503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5777347606187667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33030857097589417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.029824431506522336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.132721374866697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12518732100561172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4605300816787592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26878828395556886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25875878588551726, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5402513071737503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0926058628305708, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36165196344485384, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1044731846578222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.427389030591796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26536317038364643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.174636431475515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11332668100526788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17029793648966488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4764644195568487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4529098514799156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.819590840960132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5016799897197949, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6906125697040587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31565428594103717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.9444997230871706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06602422061570692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12518732100561172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3302583005572781, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7476815856159131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.443074272932173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6906125697040587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45929742830834286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.174636431475515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12518732100561172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3223175797221236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8550157792232036, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.214212873978507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8093457907728906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6906125697040587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.029824431506522336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.767544553591714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4442444695637091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.031649417220284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5458029701348692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4493173211758046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.029824431506522336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3072405515570726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.174636431475515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.061017368042376674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12518732100561172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9578049817991996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5866727225095791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14969686822288358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.025769619988731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9266972420887721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.259948639449197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3220189454385217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.247088086745272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8592958859247058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.055831268512596455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2500465819731017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4305836010594069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5452223896644837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0061965709841405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -6.105194348638807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5402513071737503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.029824431506522336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.228880068850697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4659984845905935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4890928474202624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9910646059943948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1749156062211585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023210630180840797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.945310013390435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5473403280635706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.029824431506522336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.174636431475515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12518732100561172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.61613012025642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9578049817991996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5666646830691937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5402513071737503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4640985920879497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9132454026882624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1207282959186739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3305774860914992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1750424466923615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8870803279690032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12702755129436974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6055250872107747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9576569355279929, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8990377479339487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2950703939624355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22750280880539708, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7735011381565737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07670846561619443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.647189810411754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6971633789407831, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8093472901444511, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6715502009501062, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6906125697040587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8081333783600524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.029824431506522336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.174636431475515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.529858725841496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9346718223196473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9577336082610871, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4866006019758604, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.844759520718788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5402513071737503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18211096787572384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9232594810375967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.506071283566255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32149583019532524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4908471275165439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6248889625837666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05307110862536907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.696298238845991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3595917176959718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3393783213187057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6906125697040587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3415145028951577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6383039478658585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7679519013459553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12518732100561172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3786558354666227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34055363199278144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0941943817092126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3862756535287204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5772896527082099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.180414253827965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2027910076783161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.167400696166434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.159655761615342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.735850672924525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3237379005871075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46343510526609943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2925486144503873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2961509646711145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.891202878362322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12848726684026013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2739247747856108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7787599649518747, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0941943817092126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3862756535287204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5772896527082099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.733325510799184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6256994058325684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3523277548519556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5600607177223544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06734893202711123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7844725762979243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46343510526609943, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2925486144503873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2961509646711145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.891202878362322, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12848726684026013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6116609861079152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7787599649518747, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4173606995468253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4562117882780299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5772896527082099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.42784031917385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2640450402044234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3523277548519556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.159655761615342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.735850672924525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.993644289040998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.354658232734801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3540016505235624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.441956201726998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2925486144503873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2961509646711145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.64177658207094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12848726684026013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6116609861079152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6765611912205741, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2040104380681156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3862756535287204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5772896527082099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.468870376748475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.616462579291194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.167400696166434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.159655761615342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.058511395934513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.993644289040998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.354658232734801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.111363369002149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2972660447525857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2925486144503873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2961509646711145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8658275098853138, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.021665602818132346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0326530107169292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2739247747856108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7787599649518747, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6107524757007721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2778626191612761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.784821543168344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6118299180448985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.949548089987178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6482443029248336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48068747628755715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3824958284061426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5764496147912794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.251504596395203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0056126825929939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.527664555668966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0348684458359954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.266995930315606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7997367879307624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.586203162541114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6046966984773082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8766250871050956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13433881395343372, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.955414152823494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33406928211538034, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14141570704881667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5288480469261228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4500051975630637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.527664555668966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9423076981369257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.595076809199983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1811726851483273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.675905439431327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3135160163024742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9223397083946641, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5490088387938552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7230996419718896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4015705959599996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.464727613278312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.538604862574986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7328948341807164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04688825682607711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6512690617772814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09938120398737152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1924331761409333, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1880837846932521, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5490088387938552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8909994827927425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7230996419718896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.624348899068103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38773252166026323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3681392942054167, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7328948341807164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23839269950403727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03118526023637047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3295437213919916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8946977852388327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49523476227297036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5783330438855245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9386840477471078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0989037007502231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.527664555668966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03929499129785774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.949548089987178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21444918231234905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08490757344349387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5222520849727229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7641679202699301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.527664555668966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6118299180448985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5584063708826301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9902537848091193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7121968567814512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6482443029248336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5452226459504366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.877420680002472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7267968551995863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4163494198983644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2116924540356699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4298661349053776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.464727613278312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7997367879307624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7328948341807164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3971745938496389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6264759725002331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19746672624730946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36493664304142837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15299999633056677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5764496147912794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9855686072727001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6197899259669932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8354325633162959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.038502030301092116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04688825682607711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28134710009957486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2823667006845729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06871211761466656, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5490088387938552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.095040167869266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9598838390525937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0989037007502231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6197899259669932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2507596995204415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7997367879307624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04688825682607711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6046966984773082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6264759725002331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8750770968426114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04814520032432895, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4221469395986948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.956333584058802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.602498719342915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2547418795641656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8000492133651833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.566367730782937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9964507289102926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107118962601859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0305757383768395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8453222630001177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8737823115901656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03674913575763239, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5783330438855245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.961584945023433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2778626191612761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17139124368106456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.557288906216434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0786370296099956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8029755804306176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.949548089987178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.396633266106464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.3940086003962002, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20855744051645386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6046966984773082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21112623534350372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6857922008288735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.37179797614119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5783330438855245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.086630142876853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2778626191612761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7498386725950725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.3708730496268835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37495350508985337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4619467375155413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49427169795293546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8203134985740855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8515588456432318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8968914362374895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03674913575763239, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5783330438855245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.961584945023433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2778626191612761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1149725046525836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.943286083415594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4603579499164139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2904292626714748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.396633266106464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.3940086003962002, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8203134985740855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.291329146962991, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16512402956818983, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.49060130575686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6748955929411576, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4221469395986948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.961584945023433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2778626191612761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7408182874743843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8000492133651833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1149725046525836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.566367730782937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9093400384426016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2904292626714748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8868233769606397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8453222630001177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.619514065925356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5783330438855245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.961584945023433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7263684286279769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.995506110498804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1149725046525836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.527664555668966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.658516638016486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2904292626714748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.543918086505689, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1159963978164114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.980405786861843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44286174255475486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.503718627570489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5306359894907919, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5213590671141977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5089294459937888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.602498719342915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2547418795641656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8000492133651833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.838310427353257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9964507289102926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107118962601859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9112760225179466, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0305757383768395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23989203566995587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45456200950466574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8737823115901656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.7233760070626705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03674913575763239, enabled: true}
species:
  - id: 78
    best_fitness: 10
    last_improved: 83
    created: 60
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907]
    representative:
      id: 9802
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8760320170594058, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.06310446759737198, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7967563922960381, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.172321129302415, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8574256156279689, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.045537762372025836, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.8962376272650645, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5642289886755265, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.252860311264931, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.50246344893741, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4103673714398948, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4682537867237673, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9800251657367156, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3209918464927713, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3008393875370585, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.24154117240547163, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.07163050965990037, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1486732079973594, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.6925571298795328, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.7228159145446296, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 94
    created: 70
    members: [9908, 9909, 9910, 9911, 9912, 9914, 9915, 9916, 9917, 9918, 9919]
    representative:
      id: 9812
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14965276414877088, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.5262136774163455, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.17855093136158773, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.19649315529234657, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.836955302792249, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.216835874072986, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.2289735383800684, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.198638277762161, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.6800772669155046, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.03763991432354874, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5775372603604918, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6163949629609576, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7018277317728938, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5486277168549887, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.888499357817787, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5706917915613618, enabled: true}
  - id: 104
    best_fitness: 9.7254160495528
    last_improved: 90
    created: 74
    members: [9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932]
    representative:
      id: 9821
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2780093944607719, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9422844333580134, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2837895569316213, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8256879163223221, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.45624695047787456, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2103405805928117, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.2610325104544007, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.10742922076282635, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5326141740418862, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.20686310556184645, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.19786301983966859, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8065070537928416, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.24829488846242428, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9280104563730758, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7951865439283394, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8651367518169366, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.270789025919373, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6870319675363212, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -5.446703241939868, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5196545127104536, enabled: true}
  - id: 112
    best_fitness: 8.375803246125079
    last_improved: 95
    created: 77
    members: [9933, 9934, 9935, 9936, 9937]
    representative:
      id: 9825
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9852494714634215, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.914956841625623, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.842899727188709, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.8743176627818148, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6868677422444058, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8900599850599072, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.649800725780357, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7090033359066479, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.063500156507152, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.3344340131251595, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3296706698343073, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6268385277512643, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5675353863796264, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.21203271151318936, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3313025866166384, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8149331768397635, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.725217579781795, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.46233574022485596, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8250512197641838, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.713259036978482, enabled: true}
  - id: 115
    best_fitness: 9.586304616498529
    last_improved: 96
    created: 78
    members: [9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951]
    representative:
      id: 9836
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.16152262588090338, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5104563988774261, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.09931175948549434, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8702034625796324, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5072657479277594, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.03913773288035571, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.44479010746409114, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2649400075624112, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0091192438488712, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.12710497373094945, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11078825258816306, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.418492903174778, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.26488697093373603, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5963331143615097, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5871941459658339, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6945711007552189, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3142304095910908, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.05585627037767, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2804803347047393, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8642088355225406, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 94
    created: 81
    members: [9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961]
    representative:
      id: 9841
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9366237036806371, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8057647532879071, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.209968407870803, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.324509310999541, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.014348341994299053, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6383242501897703, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.021698821205388574, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.09375771478007301, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.14440624749042696, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.27418234623615134, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9164796974355581, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1781226902716395, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9159887047707682, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23043155973075335, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7488814699222777, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.8506802821806425, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5893646552482257, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7595275972230895, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.906552597432788, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0542574892951861, enabled: true}
  - id: 131
    best_fitness: 10
    last_improved: 93
    created: 84
    members: [9962, 9964, 9965, 9966, 9967, 9969, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978]
    representative:
      id: 9849
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4670360325736549, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5468132249263112, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9743432097542617, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1158503658623347, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.10168368800924954, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.810088824143795, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.07313863291212234, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.16395581230986545, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.09712174185070865, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6795615373910593, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.5401100975376836, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.492595626489514, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4098978471043042, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9172411433841329, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1885687065291195, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3780934496750081, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.13844487537008465, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.679172288461514, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.05711254533206625, enabled: true}
  - id: 137
    best_fitness: 7.049052555528636
    last_improved: 95
    created: 90
    members: [9979, 9980, 9981, 9982]
    representative:
      id: 9861
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7809209820650398, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.0524400957324223, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9090098289708998, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.180414253827965, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2027910076783161, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.167400696166434, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.4067783689246633, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2509854684559114, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.993644289040998, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4552930809878686, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.8156993715261067, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.7801431052257475, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7089095718094927, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.415861865594818, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6547998931272767, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.891202878362322, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6104142722669705, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3016609936941301, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4244537928966645, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7765096752608256, enabled: true}
  - id: 139
    best_fitness: 9.28054133972944
    last_improved: 98
    created: 94
    members: [9983, 9984, 9985, 9988, 9989, 9990, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9874
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5783330438855245, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.661092468220633, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2778626191612761, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.771811170924788, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.32981094763822205, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.527664555668966, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2986998902778946, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.6577939794042695, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.949548089987178, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9731183516406032, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.2860887183562397, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9850355942142357, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6046966984773082, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8079572503058308, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6669275907146627, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.11085417029652084, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.300522878262935, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.49642081349750794, enabled: true}
  - id: 148
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9913]
    representative:
      id: 9913
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.697863072183985, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.89104145792843, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5132871352543003, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.25884871254849, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.17855093136158773, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1288907127024248, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.24381732617762442, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.8584371583593073, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2395839527399033, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.981782978986888, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.043625462142943, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2863057909446414, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7199713486312904, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5775372603604918, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.29549718942640946, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2350530395102714, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9361252880973454, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5653601146811251, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5382027038339965, enabled: true}
  - id: 149
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9963, 9968, 9970]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4179443392422137, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.21995711422550623, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5777347606187667, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.33030857097589417, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.029824431506522336, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5819767258458528, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.132721374866697, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.09295345440993102, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.42869642734026014, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12518732100561172, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1663178892909434, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1873804269161059, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4605300816787592, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.698100354878744, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8988545766951549, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8724244721465573, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.32860035431178647, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.26878828395556886, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -5.165270727689536, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.25875878588551726, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9986, 9987, 9991]
    representative:
      id: 9986
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5490088387938552, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.559881789221349, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7230996419718896, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.837087144608503, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.078531085358529, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4015705959599996, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.052698527588237, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1248920056366638, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.464727613278312, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.538604862574986, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7328948341807164, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.04688825682607711, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8758452481739678, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9056193878525525, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6512690617772814, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.013050207205652864, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.09938120398737152, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1924331761409333, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.992015359434993, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1880837846932521, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 207
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10861318014205762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04214639765314265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.014872586339904625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2830136361723494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3044792940688892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4753625895163478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18052063057055082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1675231276870208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6632711227245187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7413158530495207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04151178502801345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3757605028741347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7529938828569109, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13280074346489634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6910483199238509, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8430222255064799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6679869332692321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04070796869548815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2429884727184498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.837006191081479, enabled: true}
history:
  - [0, 0.5645262355201356, 0.006266680610695158, 0.056385116564077326, 0, 34, 2, 6, 20, 0]
  - [1, 5.133223823779815, 0.11558941206357189, 0.6280955363801287, 0, 130, 3, 6, 20, 0]
  - [2, 10, 0.3269147167986079, 1.3493007179578052, 0, 207, 7, 6, 20, 0]
  - [3, 10, 0.8979954590231694, 2.1197124357698374, 0, 300, 11, 6, 20.01, 0.01]
  - [4, 10, 1.7742579155448754, 3.0436532075488105, 0, 408, 9, 6, 20.01, 0.01]
  - [5, 10, 1.6609835396737187, 2.8565006188223556, 0, 526, 6, 6, 20.05, 0.05]
  - [6, 10, 1.3230731495864894, 2.5520310608031864, 0, 600, 6, 6, 20, 0]
  - [7, 10, 1.4632425203422292, 2.863395375241342, 0, 700, 5, 6, 20, 0]
  - [8, 10, 1.2523483471376349, 2.5143550538811823, 0, 800, 5, 6, 20, 0]
  - [9, 10, 1.2775603590145443, 2.431367222548535, 0, 923, 7, 6, 20.01, 0.01]
  - [10, 10, 1.9074323983275179, 2.960340226562414, 0, 1046, 9, 6, 20, 0]
  - [11, 10, 1.493233940766551, 2.5407081299517236, 0, 1100, 10, 6, 20, 0]
  - [12, 10, 2.263357131911286, 2.7181025210336007, 0, 1225, 8, 6, 20, 0]
  - [13, 10, 1.8949589435107408, 2.662011008867187, 0, 1300, 7, 6, 20, 0]
  - [14, 10, 1.660551107666773, 2.3814119886955907, 0, 1403, 6, 6, 20, 0]
  - [15, 10, 1.2777378336900376, 2.238035602690275, 0, 1520, 7, 6, 20, 0]
  - [16, 10, 1.4947988349604093, 2.534546334334323, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.38486582647722, 2.470981476076643, 0, 1712, 7, 6, 20, 0]
  - [18, 10, 1.143268978912082, 2.181979257553349, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 1.5976343154604122, 2.563061028719312, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.7526823650797445, 2.6727890791346223, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.8246272283635347, 2.723304578264934, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.9777689236567502, 2.7567006398190377, 0, 2222, 7, 6, 20, 0]
  - [23, 10, 1.7323394380552626, 2.566747718836303, 0, 2315, 8, 6, 20, 0]
  - [24, 10, 1.6165961826323783, 2.5633690369041617, 0, 2400, 6, 6, 20.01, 0.01]
  - [25, 10, 1.3576489740194984, 2.3024789189258055, 0, 2500, 7, 6, 20.03, 0.05]
  - [26, 10, 2.076613078711867, 2.8086818277372405, 0, 2600, 5, 6, 20.02, 0.05]
  - [27, 10, 1.826519218810823, 2.4041063510303875, 0, 2700, 7, 6, 19.97, 0.04]
  - [28, 10, 1.3793921841275423, 2.381562957503389, 0, 2800, 6, 6, 19.92, 0]
  - [29, 10, 1.6591129420619868, 2.5469576898794997, 0, 2900, 7, 6, 19.94, 0]
  - [30, 10, 1.6217795934130677, 2.581584972065965, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 1.8231866861504906, 2.650510934720371, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.972822991737226, 2.6195149254637955, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.003365281899205, 2.746329021228586, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 1.8524107116289463, 2.924502490742004, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.5856964956195645, 2.4503023821977643, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 1.7254639493011874, 2.522157609221088, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.5911722850672485, 2.437541192997184, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.5654491324167419, 2.72427334998134, 0, 3800, 8, 6, 20, 0]
  - [39, 10, 1.8867032368011343, 2.761868063779012, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.6339095641508878, 2.6525525009189885, 0, 4000, 10, 6, 20, 0]
  - [41, 10, 1.9991064439725468, 2.6625940189299024, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 1.757673731852043, 2.565430993404551, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 1.8350905082610618, 2.8581449654314413, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 1.9499609725227969, 2.9280831150702102, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 1.9672492170678788, 3.183390123885951, 0, 4500, 7, 6, 20.01, 0.01]
  - [46, 10, 2.0299023090982202, 3.117030356200408, 0, 4634, 8, 6, 20, 0]
  - [47, 10, 1.5948568230257203, 2.8871871466720345, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 1.7292611768703723, 2.56048020731897, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 1.8557164370771622, 3.013702236871705, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.858571897405522, 3.173736289356614, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.1869695085897143, 3.106811629283596, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 2.0279122000762526, 2.9322436642677236, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 1.8741972618714362, 2.7766710015854743, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 1.9820021241440633, 2.9210657722294036, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 1.6562063100418742, 2.89439269025949, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 1.624193834393659, 2.608127767383247, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 2.2027992007864152, 2.8319849923236813, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 1.6125570253421466, 2.5613886303363427, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 1.8352757296644, 2.704045991141935, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 1.6366874565770972, 2.5030900778288108, 0, 6000, 9, 6, 20, 0]
  - [61, 10, 1.6985734721187544, 2.4836245380692508, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 1.382030633229302, 2.205746218938889, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.535202765778495, 2.4942948039256976, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 2.083703062812771, 2.683332567946415, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.7192617770533294, 2.7573402222341126, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 1.8252756447032175, 2.7543210454315976, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 1.9619188270571917, 2.9056342589642608, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.9851253498069412, 2.91084945483227, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.110706444598885, 2.9737707449888218, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.857247211329061, 2.4566116884202795, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.9170626495968006, 2.544777143071662, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 1.810692413151217, 2.5636340935052693, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 1.6030100565082381, 2.6048247793517683, 0, 7300, 11, 6, 20, 0]
  - [74, 10, 1.8588366690522238, 2.786371721904908, 0, 7400, 12, 6, 20, 0]
  - [75, 10, 1.8122993333257267, 2.666671550564704, 0, 7500, 14, 6, 20, 0]
  - [76, 10, 2.1020270468496562, 2.859802421110396, 0, 7600, 13, 6, 20, 0]
  - [77, 10, 2.0829986014097117, 2.7093966573288384, 0, 7700, 14, 6, 20, 0]
  - [78, 10, 1.8472983889126238, 2.985073474059461, 0, 7800, 14, 6, 20, 0]
  - [79, 10, 1.9852436139217398, 2.599786728544362, 0, 7900, 15, 6, 20, 0]
  - [80, 10, 1.7518875294194034, 2.668711225083554, 0, 8000, 15, 6, 20, 0]
  - [81, 10, 1.8456117312202827, 2.837684535725956, 0, 8100, 15, 6, 20, 0]
  - [82, 10, 1.6606504588281215, 2.861074983509857, 0, 8200, 14, 6, 20, 0]
  - [83, 10, 1.7124477974518688, 2.8141591800585677, 0, 8300, 14, 6, 20, 0]
  - [84, 10, 1.888672984122738, 2.7332083517945702, 0, 8400, 13, 6, 20, 0]
  - [85, 10, 1.2664022121602916, 2.6843245873808677, 0, 8500, 13, 6, 20, 0]
  - [86, 10, 1.9703146934840143, 3.0901349778807963, 0, 8600, 11, 6, 20, 0]
  - [87, 10, 1.8833079610552028, 2.683282963728804, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 1.9980912255238175, 2.8118903447001196, 0, 8800, 12, 6, 20, 0]
  - [89, 10, 1.8832646826267763, 2.710909577148146, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 2.0020492222462924, 3.072888687166927, 0, 9000, 12, 6, 20, 0]
  - [91, 10, 2.071206369314318, 2.8585780862877765, 0, 9100, 11, 6, 20, 0]
  - [92, 10, 1.9108962310608488, 2.8403807137478636, 0, 9213, 10, 6, 20, 0]
  - [93, 10, 2.1160064355492083, 2.734202020307598, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 2.295171026459466, 3.3030169133130394, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 2.3046997793008, 2.8789453712879323, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 1.8381230973848122, 2.8471083357892804, 0, 9600, 14, 6, 20, 0]
  - [97, 10, 2.0408198759975966, 2.871056519461399, 0, 9700, 13, 6, 20, 0]
  - [98, 10, 2.103011655455974, 3.148458979518264, 0, 9800, 11, 6, 20, 0]
# checksum fnv1a64 54b0578c399aae13
