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

rng: 15681850865952329966 2231606625293809954 4920779385283561987 12327675470676955013 11653294993285315823 2012002082188473686 4054240282937842578 13250798104758731069 15388141269894840835 13645334597076968893 2984750122861829458 11648132057506046853 3116191433461656912 16103144793999417560 14408341223039033278 11345297406261499860 12037902463095381658 11084043436658452118 15694095306875836090 190352326980435644 2445447090778725583 16435089536319187801 8893601866939431910 1563010159225503899 4740675028482133871 6539675187039632787 7306027583248034654 15365481020973996305 12908827373476388591 3148773760818915437 14210391873436248530 8194057275282270090 8561112519638398619 16348831801237465220 15776839726164697470 11851059888698034702 6583658547641550990 7304859095288815056 17435778087597571264 3805926034604813630 11937449754831212384 14351993742470290772 3188296121669678218 1275267797939908793 470103491407530497 15217809561310903245 13908430962432022564 2446140144868371196 6547803783596749047 5102180234639896080 14852519951590734735 4372271111421153167 9151542747329983051 17085281166786511878 147075299877026883 5569106474075349795 2130978697094439294 18033295193856007122 2302433167212241021 6838019119509988372 12603034874537301175 9575304685124035970 10565412813926198949 1500215565025501154 14569789812466947111 11234240247261861503 10093055739596555166 6805372389454197355 10553747616754020945 5151460297486318668 8175870592953164397 7627158419772891984 3938990845776244980 9165010412544481636 6121178301204429815 10997870219113343135 9438949618483037328 3484469875458861659 16129324025139815613 12368247442456156075 7083859125963130413 186845440727164747 10058855338267782012 5114284427535149794 7553837258707815704 3669083431980149099 3641414219296136342 10334784647917128567 5188363128655685716 9283992493584202986 17943820819765264747 2319113723950253206 14479544517165427185 14322913808053255306 5945986005024052816 7743588243688346907 2404677188976398571 6124116183201820999 9323852059402452948 17027135776166316002 10507532759291190160 1539502369241688663 2256749336670116169 17656137473883735390 7200122359599775812 783571362232963705 6122268238276510433 6660435653282129743 6640267981820469442 3056645888505155399 10110263590549453573 7000975184385837145 11795745388188181085 17988006069593758572 7453045952716311061 17918629266104981123 11478307889944413702 1306369858465206183 1724059596821477750 2064399421452908378 5817618777817967126 10314981932191864612 6008691374244772762 5580779421447532111 4634359764310097093 11213509600792577418 18377364182591323641 460423614241627144 14993385339084836362 13145120725511572534 15465655254007731402 3225714700881572942 7846009185193714246 6073475044446456568 16439482434989583644 12623763355264534427 3059297200481019393 12236271457833257947 13003454631192558610 13548208289391543139 2414389626759120290 18310458479845773594 115240010668037815 10701964529013364278 17783278254249377229 5990320649457799311 165208850438358331 7847348680020841794 11899379785634286177 16147378142939453069 15356166649850900877 16794378740143248341 3005261079298600190 7297792130104975491 16599195740314871922 14186431705353931289 6072824633515944064 16887067470095483990 3522430384889618568 7849864282010896983 15949147736561168201 13268907406913447339 4230516306123346818 10601709860498786954 3155315245928992001 14750536938771130511 17491463647858267457 7677673197506457290 16254784037339317117 2790783032078487084 9667109615798283618 12833333415147882833 13788348491634989633 15468438320192572999 1387011979162892036 14390780611148053284 4039824614809614046 8584698058039936344 16291361872896334257 17665692285822183164 18264660901991994403 5533979623986095008 7647263541978915065 18324463804992260641 9774863421916862692 7547263942250059808 14702994000068512474 16251597690209364038 16178171537753792285 1756658793280330793 2508424319430351528 6546919405717960868 12189390391208578569 4000387091421811117 9006317191566047950 10236883533399264299 18253421227488425038 7378402392352467188 14500739409194576393 18361480312252514227 4834515852377392955 17248715261061251717 7226472835144883741 13939041418923962707 5989925239308046908 9054812367648718579 6788279111212399023 13212906177619767788 13871103397801752999 3517688900793095735 14591420412130557183 15664824645688652427 6534083543400997931 75178916538857468 14611551179207277342 5660463338447920070 13526601381496160631 7366597207568122180 1328924855318584549 8903925673658145773 17737895176217881238 5740460852214858400 9873342236123808889 176083314939744887 13607294578352916627 8566586292562017110 5387780614183391902 9062537655247945947 3710955699453541669 12123391098541933242 18085540023488308536 12750070352817465538 6426354511761647675 9584699693255258703 13740901397757695734 4194872904540528179 7727082700304537524 6931037538216420625 3638115751453429379 714587498982783022 14101634493988354422 3693501126171991816 11479677847140449337 14800160686800666377 9367770075551383108 13599844573119190300 15603787540223107318 7780094183556374006 7421758073634530941 9883188541517346812 17415411613684068220 6028730577999990465 9108012400144018009 17705330508256745979 15758309832410906674 11063086732147371605 8202349930179410449 6467884202609519549 10596195781889537732 13747507295398528793 4231385859345237262 11973784726131038482 15755294169956415102 5144352381227712591 7412405348508221038 7615503466227516367 11414247941154575759 13579776443338367659 14325024563828168071 5992477155690481877 8077628134692993398 3077381385926346025 5097670926382147822 12799628190329987303 10381239720583131353 3296967926888947541 16144727128598263301 7791237947637955035 1501501279924897335 16173407829832384370 5072077622389479154 1360609736158625279 17084258734253631091 15752410023078300655 5008267708313346310 12599119091348007704 2675302824468764253 2018322755795189874 690080420147972076 9927799224861347485 9391264051154539086 8655395125853626171 13129773382475751262 15978278559436631090 232443584136655426 6349416539727486590 7528260175203221070 17117191424730678381 9538542271529523382 8267467018528297510 13342454722606860643 4691017078682731453 6495450587584680931 3877970679566614745 29231128894156771 17179949440794870640 10003917688978501142 17727945372485279388 8921789464823032809 12636543779809995151 313785102325205257 11771555937514095214 149
next_genome_id: 10000
next_species_id: 17
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 10, 16], [4, 11, 18], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 5, 7], [1, 5, 8], [2, 6, 9], [3, 5, 12], [4, 5, 10], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1587855762035433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.865863691435403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46331018837629223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.037574079399813665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7707676434206756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1920123478870848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5232682753082305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4038699420368843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.013444907948805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3205101040311606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1796605796212347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0536297059243847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26695812680791575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9282558479661422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06040432528432427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.575565357266912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7064572853769748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7453385491301245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2537360662698619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.445428072932915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8707523198493181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6679794832296935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2670895480813904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2801861682615736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5004767600056476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0594298683720762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1872454756483997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5892506884496489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9969919291209841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8320310627522445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.013666904086389708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7310771413220714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05861988670343296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3980831159547455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7960626765319659, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.368954841438005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15008767117176047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5332206713299548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6704287949255613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2686288898651221, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1791897546137369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3761612536806382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1387234230850343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.00606789161522614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12220416844367368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7426378961863085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6086934301835882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0445517274174163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7915842444974497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.049948879814209035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.94702290292562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1673757908189335, enabled: true}
      - {innovation: 11, source: 7, target: 5, weight: 0.7839725276042233, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.32951036808119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9446853894533012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8971784979542419, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6782843396877066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09953297004780426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7915842444974497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4317907799810006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2581218542982495, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7166196201738506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6159107480833566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8751227219173188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39857862400900845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4027073669386759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.981399353330333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0442244486651138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.052853290047684, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3140180477795628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.340721709553967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.385664347785215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0564395727917808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.162666410045291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2504033984667533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4145835759264835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1673757908189335, enabled: true}
      - {innovation: 11, source: 7, target: 5, weight: 0.7839725276042233, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9356442246094026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1920123478870848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6867223631557793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6853500351297801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23212060666626846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7161022557139056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7211595995430973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5324485809177455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4027073669386759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2446866466860753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4242522577974289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7795698192109339, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.340721709553967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0263077269215595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7297201425791409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6765412183931063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07642771865896153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.055139974456419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.813485027106347, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8753981031259697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7596426860771701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.741526336644732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09268970203850901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06040432528432427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49990470367329265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6883752392297176, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.209135763612827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3317002933313336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1541140742980035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8097593759824924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12235535783173535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14340746497490886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3727702312218464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.94702290292562, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.702396754837121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0843735030639974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.162666410045291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7626560204065136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1063511955866887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29360017672739486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8223140454440934, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4148948116056368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3834743307253627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5518542415302937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3270570517603937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17684516693986307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.100755521335756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06040432528432427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.055139974456419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03558681574128353, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8562489010572497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.340721709553967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7436384426392877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6023156483491561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05758446453112559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6169228539634227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31562569698690834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5296107555115893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8943477935681483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5103503424580245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4007413861835751, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31562569698690834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8514187870878778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6947493163072525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7866826549146683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7297201425791409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.161083167399341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3912869101330006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09314892623748339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.667042705032522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7694989178977054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2686797545392694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1829292436213659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7350813415168065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.050604141377847, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6123311621978471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3980831159547455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8223140454440934, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7161022557139056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7211595995430973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3600571112969708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.45278471154438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6594985287023776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5607818309551096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2899490950645944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9165038018708902, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7161022557139056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3341501252967904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0445517274174163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.162666410045291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.414667485999701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2504033984667533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09197777116098288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6113321400578515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1673757908189335, enabled: true}
      - {innovation: 11, source: 7, target: 5, weight: 0.502204144110453, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5858821066250379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5764270954144763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0445517274174163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6457448878839779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.055139974456419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03558681574128353, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.734589726432586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0824835061426259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.32951036808119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7161022557139056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9215965627754377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7032021374187194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.786552811496501, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4148948116056368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4459159862417477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0445517274174163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7062006651672867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03558681574128353, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6248872306037003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3937762081596723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.046775346332095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455034464978453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6573112982324189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982005398238822, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.483637386583629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7404932136630031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11141000031460527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5916520886475911, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31562569698690834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.403184290386877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7101081900850912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6679794832296935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13871629656479542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7171385163846197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.385664347785215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9276926791009918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29113338927986543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2504033984667533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3165243236464009, enabled: true}
      - {innovation: 11, source: 7, target: 5, weight: 0.7839725276042233, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2740450184554408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239538270946104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7485775802470026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0536297059243847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3116494105868707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8085354549850612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9454898268361908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31850748482202607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8562489010572497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9144923845169557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6023156483491561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17623937903164422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2033803166764705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3182667344602885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.046775346332095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455034464978453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6573112982324189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982005398238822, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5149587774606793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.558620249104163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7064572853769748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39857862400900845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6041635677254047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.224690872944141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0380119451661933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8846662373518496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4300114488923388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7032021374187194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3972989596103096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.884897245347968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.047364331521443814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06040432528432427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.274531836700681, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3322135119007585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6685864293613049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6193404348535239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6679794832296935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6403131516837997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.786552811496501, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.601458781462507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7218430854564754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6123311621978471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4027073669386759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2504033984667533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04139882136960921, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9996877404248963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1673757908189335, enabled: true}
      - {innovation: 11, source: 7, target: 5, weight: 0.7839725276042233, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2452871536617038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7161022557139056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6123311621978471, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8846662373518496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15114995483637939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7032021374187194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4148948116056368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9702933888092473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0445517274174163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8683049785277965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05897372351235197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8146179514742422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03558681574128353, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7307018325187444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9901534518688646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0711736679305797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4454192192716144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06040432528432427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5142027574221648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.340721709553967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9969919291209841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.770248711282389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06040432528432427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6921337598600061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6134596755373085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.724148863453082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6023156483491561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0094350306117559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0414159454545393, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1872454756483997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5992396362799091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.973819631741767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.573314484345331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2801861682615736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7064572853769748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5130929049145334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3970180225999536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1872454756483997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.004660054894340349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2429995202411845, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8144169759043598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7915842444974497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5136358500581548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.94702290292562, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2625156289498718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9029400726121539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6045730906263789, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4759313800488838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.595703357758381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8562489010572497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7808956763118649, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.67389680448584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0445517274174163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.273611924119468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.055139974456419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5240301263602011, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13144266176131125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4454192192716144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43239740223279477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10589614354658106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6859849434656418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4955855252526167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6820124463662731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5300588969283906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7297201425791409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.162666410045291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3912869101330006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2504033984667533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09197777116098288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1673757908189335, enabled: true}
      - {innovation: 11, source: 7, target: 5, weight: 0.7839725276042233, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7415585582717634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3980831159547455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6325680814366661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9785960519628065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8223140454440934, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9282558479661422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257267808050702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2141404966134262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7178458861712522, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08877049530426118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.526025137468436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2464514164145135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12641584440754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2929939785763356, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2452871536617038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4191180819266362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9994649261401056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8185792490916477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7737837932507665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9237021005539192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8562489010572497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.368954841438005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3486139849516428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6023156483491561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7635846886833833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1240790398475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2199934809572563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5897037912398262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1136571503356099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2075484786179638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19321332918265077, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12331328357020815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.011955660556675074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6685864293613049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9098845894399006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31524629277193983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0536297059243847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664960773849367, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31562569698690834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9732372690198974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5218959811530945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5985470786592766, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12220416844367368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3704263329023245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6381595036164143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4801940537621545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.015010033891710281, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22722991977804696, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7715505497545034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3182667344602885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0245593142576326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.329417477948819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10378436974614261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6023156483491561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.362135902646431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8523357580384708, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12220416844367368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.385664347785215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.041035422957282464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7239286708188102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.162666410045291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7453385491301245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.495854330687267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7748453536610387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6499761854750563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.871798607077753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5815867652016201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.32951036808119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6685864293613049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2252736024051822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4785071752102514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.939683381503215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07722529119226504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11436844338233043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.786552811496501, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2816041246422917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.434092217253098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3317002933313336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1880576291462737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0445517274174163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7431328141004518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15114995483637939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9237021005539192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03558681574128353, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0585095913733615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1599865142784933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2068582751671317, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.340721709553967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1920123478870848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1494316549081074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1278319831101471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4148948116056368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5332691798750444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6756776106223934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1541140742980035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6457448878839779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1741345316924632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0536297059243847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02426331455985342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7813477628545042, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4967372569776696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6685864293613049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2801861682615736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7064572853769748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39857862400900845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44330562572960047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.786552811496501, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0708423648337926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.368954841438005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7497237040964422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3621384297249843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6023156483491561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7023806849257479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15566031241342426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29653826160969726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1673757908189335, enabled: true}
      - {innovation: 11, source: 7, target: 5, weight: -0.13251946159354433, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7161022557139056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7211595995430973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4027073669386759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9848266486755586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2609719007925477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1950900518007437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0956300267737102, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1860200966657416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.505264488772892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.329417477948819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.001599852018069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6023156483491561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9661780705482363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15299510653951992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05758446453112559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7795554170501044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4454192192716144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43239740223279477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3980831159547455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3191145038692724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.883356712143274, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3182667344602885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1920123478870848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7466765777717639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7455034464978453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6573112982324189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21547255748649957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982005398238822, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3225284393917956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6685864293613049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7558314523920644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18454356181524234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6457448878839779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.100755521335756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.055139974456419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03558681574128353, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6920950324734869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100500174714322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3412470481154917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1416078080934313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7639295572481353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620947826756271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4558871793801962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9773448646400215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0724549618929735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5977688108145722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05758446453112559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2452871536617038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4191180819266362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.810914551327691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0055193660210329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3797543870833366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.125364783887501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15114995483637939, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3826749338605291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9237021005539192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.50821616156733, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0974474929724447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2881302402060169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1170558464994091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9587917726103155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1916055512393957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02826466730855204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24017619504534105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6300476456004926, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8183150938195383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9322632291682459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065240623166867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3741907230666594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.058598149620828655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9658175918851837, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.028988818838643515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2801861682615736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1179907433038243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7297201425791409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9537986641009533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3912869101330006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23072850605475181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8084573223912181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6872918786366013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8351973357943163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.84429717502981, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529221366577772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6457448878839779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.100755521335756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7777013828485377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.029133316733073608, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35379764416130777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.368954841438005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2018947917525724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25500986277901755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4012669237312871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25831019379267295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7139782845544149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7064289239850892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.562284228158388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8126623308228134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8884429002714809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7915842444974497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4104225782964424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2446866466860753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8720999475104565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.94702290292562, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2033803166764705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3182667344602885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5932881259597362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10040689202680042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7640308335809651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.100084481592723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8312659267326847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6573112982324189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.698646260380761, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9875
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.04778407346028879, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9610110637463565, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5021670404014036, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8413915310390887, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5647608804882494, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7805551494952557, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.236643632696173, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5996041165346881, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5620535973303644, enabled: true}
  - id: 16
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9923]
    representative:
      id: 9923
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.702396754837121, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.3320182618461045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5300355562441618, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4614958882450735, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0843735030639974, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.162666410045291, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7626560204065136, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1063511955866887, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.29360017672739486, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8223140454440934, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 451
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
history:
  - [0, 0.5492940768071876, 0.005492940768071875, 0.05465407057002305, 0, 95, 1, 6, 10, 0]
  - [1, 9.65848899882067, 0.2368573889977169, 1.0975371142464014, 0, 141, 1, 6, 10, 0]
  - [2, 9.65848899882067, 0.6129641235974778, 1.5258883331868258, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 9.65848899882067, 1.6047903904044198, 2.247289949864355, 0, 300, 1, 6, 10, 0]
  - [4, 10, 2.1275389518373324, 2.6170617758044767, 0, 451, 1, 6, 10.02, 0.02]
  - [5, 10, 1.9081028835016278, 2.8336531690138855, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.5675169981710826, 2.87871811512842, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.119716015584664, 2.6959881724165284, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 10, 2.4268522172066294, 3.068480147780566, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.9454008475705964, 2.5861863290784064, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.1919618761002466, 2.86625418832208, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.4812712162981576, 3.2524294106299436, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.2633544423046823, 2.9820566393520043, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 10, 2.4750965526663626, 3.0946238050326516, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 2.1970168672515737, 2.722415260829972, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.5752206166281013, 3.212297853611765, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 2.7865551281847716, 3.2176506368738846, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.385309494153049, 2.8525490586020337, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 3.1026935855950195, 3.2965007178482417, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 2.6076514249589207, 3.027687722563417, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 2.2618391485845675, 2.5632839380017542, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 2.4985068152899244, 2.774958053680733, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.0153892971968643, 2.5528616224879563, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.474720562419093, 3.2232773492184372, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 2.280613306591616, 3.0051719813185733, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 1.8422329387919887, 2.512199224011475, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 2.24333576671513, 2.8854338316977097, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 2.6540472950109795, 2.776765017491025, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 2.473468383805515, 2.913640089560498, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 2.937081129333227, 3.2179137929676824, 0, 2900, 2, 6, 10, 0]
  - [30, 10, 2.8275886751058437, 3.412992162492107, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 2.6557782509301835, 3.024209883766447, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 2.533729133455926, 3.169403914145017, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 1.8118885548311967, 2.6080503041311216, 0, 3300, 1, 6, 10.01, 0.01]
  - [34, 10, 2.0398278012425775, 2.8554268569818317, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 2.0186079566689146, 2.623972985600377, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.2605962117120955, 2.5315418124899676, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 2.0554437032170054, 2.3374335328159113, 0, 3700, 2, 6, 10.01, 0.01]
  - [38, 10, 2.286997227314172, 2.656328373694151, 0, 3800, 2, 6, 10.01, 0.01]
  - [39, 10, 2.4387233071622862, 2.603443500586874, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 2.554544033156706, 2.8692977543536884, 0, 4000, 3, 6, 10, 0]
  - [41, 10, 2.196737905119721, 2.140210773996445, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 2.585111738729304, 2.8461699255927906, 0, 4200, 4, 6, 10, 0]
  - [43, 10, 2.5210630094606667, 2.8722203819320846, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 2.3135478220225982, 2.8480958872097304, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.2537388770202247, 2.576164129846046, 0, 4500, 2, 6, 10, 0]
  - [46, 10, 2.4319221328043996, 2.876285935029195, 0, 4600, 2, 6, 10, 0]
  - [47, 10, 2.1885453486888604, 2.555135802773835, 0, 4700, 2, 6, 10, 0]
  - [48, 10, 2.0858008198542346, 2.6784618192414222, 0, 4800, 2, 6, 10, 0]
  - [49, 10, 3.0172163050545078, 3.2900838968749366, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 1.98403453202717, 2.7247449797502936, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 2.2947149394567843, 2.610510168032126, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 2.0054994807400157, 2.614020416262389, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.780300600550723, 2.1693303533331063, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.053703946116566, 2.4926286256737846, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 2.4985530565504295, 3.1035629000054823, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.906088518768052, 2.538496853144579, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 2.046008178142243, 2.589725017809352, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.7406888146740969, 2.46073872425867, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 1.6084049681982597, 2.417333508157539, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 2.1473498185106346, 2.948514805842628, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 2.330371858977147, 3.031475917669096, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 2.4699429959645944, 3.069287161221003, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 2.1763929016164356, 2.8197550635857134, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 2.135001745526339, 2.7211292294903475, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 2.0930406936775494, 2.712948725496969, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 2.187001583787211, 2.749034798651478, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 1.7892819408187117, 2.528349173055136, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 2.043291785888903, 2.5979324552078418, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 2.2149448739357513, 2.404442595357606, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 2.105399034805608, 2.329237428034533, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 2.1652217553031075, 2.673176163965153, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 2.097135769531538, 2.7746130447554114, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 2.244080632505854, 2.361278115529485, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 2.6210135085695994, 2.5813965954696343, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 2.760485805850781, 2.5334446888000675, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 2.654733109678601, 2.561165018980828, 0, 7600, 1, 6, 10.01, 0.01]
  - [77, 10, 2.757058074514266, 2.814673578303593, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 2.3929922414985096, 2.709499539724095, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 2.806493208253112, 3.093859454595904, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 2.222498747442003, 2.9916572967026154, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 2.350122478810286, 2.8255564688610315, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 2.0515289215852626, 2.649417889908118, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 2.2690683922682964, 2.5423363067697986, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 2.1643037041845874, 2.6685746933084786, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.8817487085830535, 2.6166724791848694, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.9845517501252479, 2.496219824930107, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 2.2882457005052537, 2.6967355745915946, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 2.382777994771874, 2.477872680629223, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 2.4270969442998616, 2.566029329279208, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 2.0186526042325967, 2.110892450863585, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.1954309044347404, 2.5497940722626176, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 2.0831519806569423, 2.444956674696721, 0, 9200, 1, 6, 10.01, 0.01]
  - [93, 10, 2.0335333107925386, 2.8709245930509697, 0, 9300, 1, 6, 10.04, 0.05]
  - [94, 10, 1.8436156931362426, 2.659554700920604, 0, 9400, 1, 6, 10, 0.07]
  - [95, 10, 1.8358495468670737, 2.4100959535019593, 0, 9500, 1, 6, 10.08, 0.09]
  - [96, 10, 2.464000104150728, 2.906822861309976, 0, 9600, 1, 6, 9.93, 0.06]
  - [97, 10, 2.213770047576904, 2.8870905749410216, 0, 9700, 1, 6, 9.87, 0.03]
  - [98, 10, 1.962183125499821, 2.6115095395384125, 0, 9800, 1, 6, 10.24, 0.12]
# checksum fnv1a64 74ce1a11b6a88a51
