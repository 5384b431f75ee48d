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

rng: 1869409924245880764 4660428441139489906 1660028679703241926 11849937453579742732 5360642431999779843 13109868252881912680 10076009884509661727 1879891394527422654 14309054006009859995 5166617302472743957 11615680303157475937 8154883744118654951 14088774975521776480 9906300559036534464 11579433942901784333 1799363722746910269 13076798797532721407 13613401222961263893 18291809884038213672 5009382804445666962 12871465139046593055 4517030139260476780 9821733201563857314 17895439949196832367 17693785292092070435 15594931474055666441 12903337645509223537 1466165915056020012 2385645196040716759 8138836944446652574 11443808397984700329 6563946203123073064 8705497094029671229 13438706274179417640 14493513075210690911 3695495647525624728 15317877560250457697 12702087611358331863 9841272028210923830 8084451372467216850 8085206606611536990 970065867792133154 9767899547778403971 7125612294180334934 5562859768169905881 4277855893845111294 5337291471315556215 14712290725850031889 18259996756906693243 8568996260836530820 3038195003316246981 15904225942116450480 8515478074264890034 16037635774218375242 12172329967366045001 16869532606383651611 6745266224640000933 9384805637727111707 17582322386858159756 18000477973668833134 6126949352517275943 2035567181534646736 11649171572073282942 1522006387375467195 831166657406166670 2262305798641484408 4450042911938624558 5275530960637149058 14949622359795874799 16781881311043979215 1678767205437493080 3015892516985667975 1554302373740218315 11457245166930460340 5787563835845499298 1993391807718122128 9681504672702166328 4871815576240191941 11114491387825022695 8953954826977757460 12164550680049013869 12404366123185318118 5731785971291591760 11597742129894712018 4923142464050630204 17612840120645102551 13031004218770724172 239681876248831440 13895442157425002097 5097840556006937916 14916122901697845852 7948801949674404830 10199545088749114364 14662623369654768828 17997205428042637253 8279698124413998378 14980715519083647761 13096243968608483289 9985616794264802171 3165798757460000551 16737690678599763349 6642183517133747299 18126728668108735168 18018717466995637474 10906220273993193620 15267581956001411294 5110512316233395556 6806826021473768244 11593009136425156463 5438738455433262408 6089525917259092742 16368234790495421736 6946095378266877981 15718069945317495858 13458820712503781375 9604323204518472307 17286491781785369953 8982683520667093878 15534929874404409038 7366837764437021123 9157304124275902275 209162749573689449 7815470745978689665 17196127396278839159 13671040102922447972 10341449249911755378 110718718328286735 11307305455581206949 1199457048867525586 4854465480314685416 3171217523974724244 9045027779231253938 5322674323486163311 3315579729661757531 12003090336277100307 5452985152211980626 14076331236777450466 14005890345193517637 525418449357264135 8246698929796275544 11855809060717437023 12095034209948007248 7139546749234031286 2463182330307554354 12040634994380010761 12782862333022336478 18250329372104572167 10967901141555244771 9427190106461199608 10230820635321446663 8522836558544231355 4467293781730429259 17175081445078774323 16752546207854146559 16349353475417690316 10823742246106862879 5614799703193942413 4008687875398672066 3540912889872728682 1610708881781638121 14335590789853468899 5481916561364748157 5001461762044452909 2885248179291946845 16693915516228125440 7288342134539420998 16217304135064268843 5945085853428693876 8619362537115069416 6367558570067496146 12544449112591944055 16667990907105253655 10350295719171832039 10987580852049863292 18299582531966392276 374756540231664805 6201464468390635536 47722475078406012 11897717252798342465 4429720902391805244 4244314759750907753 774233300760892572 7356421303249044974 4191334658702591139 15282363685964361013 2617409769322690519 2672105062423122190 12085434219028309807 16643751906510678133 8024356042646641241 2288251711395469050 11133652906729972355 14114010025477188041 17466394160444290326 16708530449235314637 10582308195848861234 17101994614254050317 5976990650352733638 6796517421678505107 7522568043067351171 4792657689075735664 5053084136463166316 8505444283718414582 7103826086674169637 630675027819405669 4974060879398577858 17987424617854261363 14137802394475304337 11527181781183009756 12203357637855477042 95935844063004543 3452312945219880132 10417052656386331802 15683203441361838737 15246504259312892740 6282114633098092624 1926042309739073319 7086542845840387280 11847776803224595581 4093919230765504947 16766937873868803876 9225080110813060318 4866542851377139448 15921363557737489061 17039725875486917251 6762977857835633423 17036649888267802770 7776373205407534435 14972047948827536684 7519493158976903957 12300685955558949695 16221230449090855120 6002760198263781088 15288449449341224662 10849223197550904597 4022077929761364692 17189842402365082684 15964276526862595928 14220007040472088965 15805130174986698294 12346905993165296371 16021341962395476368 4289448839319255861 8126830583948968616 4105012634353090611 9744608970805294121 12583516001534842904 1801328205717561388 6621664757059840050 16545449525006154281 8110188650048046856 3308802680202178223 11248320332585197767 255586051367340710 279714296437990370 9542017139190298452 15862478032792896276 12368903051287649121 10827309735203133771 14238099005554440540 18067594106148929159 10302879111398866477 18438128864774927809 12365556930621270099 1256732500221476446 791049949785381222 16680791694605148436 4654845271256643842 16451849218546091447 5350925579470501752 420215364883072317 638574392757917087 10103422320108395688 11357973301076942403 2256959846555795309 3884195634758714837 7625831757328396549 12657944239351290155 839038798116780237 16927778976647957986 2843239057544917278 9131970127012001203 14862984129399155850 6537492066650570093 16887249742116013369 8321244110030985998 9159772130591504473 832078156620272681 12399398164213452988 4273536566518824918 16938932715262145149 15103368943441319812 7168465542146472366 7423139035443306271 11840684909726895207 5502428117750749546 3973347816766129401 18045184685849860559 5457740888451458238 16782167069088778562 3942297716794942457 9142388765930371663 16152015220898219684 13927268924616188444 571627993635869315 1382800187662637741 6268829030672668827 3860809052339775616 2926720339072259643 6975759362792318478 2642896234544745469 15099799701621795521 215
next_genome_id: 10100
next_species_id: 38
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 9, 14], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 6, 7], [1, 5, 9], [1, 6, 12], [2, 6, 10], [3, 5, 8], [4, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.899312419675346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560820570757863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0685168262169271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.431448171616539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6584086875075537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1921126621549882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5102241432453782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02403194535601655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7336882447694131, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.431448171616539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05051241043522048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6115789749601095, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.009222180012921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2825455877735545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5152497236758977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8090912089706668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5149807974317213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.371138078541387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560820570757863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029032743715321496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8622086473001135, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9062826906356611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.69500139357941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08900959924347174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7931812596188669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35920745878622196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5783206781827369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3871948355037858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6120278400049733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42976920263367346, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517989365872882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5102241432453782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.115135937351174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02403194535601655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8230009372586886, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9062826906356611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.69500139357941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5575089860479636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.359670485485099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8868374334935178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.447608591906504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5865267646129588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19427560634977056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8338287363431516, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9610925153911243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.957802830434918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06012173493011405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3494761817030199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0882529917578696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07063161623811087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7079779874487198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9993992255822675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1633188346880798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3684526892113418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560820570757863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49360228651837446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3312621059349119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6279663243073463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5102241432453782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8547575809629924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04938386779202328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3871948355037858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02403194535601655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42976920263367346, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.431448171616539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.071233899613577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.035819160341696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.717625049135275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560820570757863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517989365872882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5102241432453782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7175299967341451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2584797010719525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7693819730932754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6943566510480434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.515739766390233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13511804645836917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5380742691582534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25454725037427695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2723804941630639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5878618386544723, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.074390058918916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1795565713366963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4338577718680308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03601811318805126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3604529953047, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0530388642206618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.452692888403698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.262793118477051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836506968837741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.794907899318821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.027899748434356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7408050880646848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5380742691582534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0416390078323117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4739679896449007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12460207862524197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43587776038273585, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4277686244542864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3600460852822567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8547575809629924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1823892210792994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5844770559107446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3178423696410405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7815968972469319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8210210070008643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01671237375053622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0564163599095619, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7079779874487198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.765199782390647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5075487703364385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.119369963722748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2825455877735545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8934546721494243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517989365872882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.379163919836846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49730404381157356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07886170526822311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19969322416574575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6760561896056462, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0507181438533404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.998349676087675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7682100809667894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5052510426000988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1950980674968007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2719562138501948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2115426496068609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5380742691582534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35920745878622196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0416390078323117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4739679896449007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01671237375053622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20918425017847309, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8867377022377807, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.390033142260958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292440167500812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6153638817559071, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4138906689210922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8867377022377807, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5765665840296244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38020132424782016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3089274710438437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3783873991312872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3848404827909774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5000885392914014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7225032068538425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3216083619972683, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.14703628656742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9561308754501316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9147008797935837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26180589024377904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44784075054066225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05909534677959033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.76341893696759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2197700296656082, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5454322873057338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.635589784961492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9252463936701465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3848404827909774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7225032068538425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3216083619972683, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8934312826440209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9422006248854728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.135587468897108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23508490733349952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.358959514298375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.065862570783498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3280734946623047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.760412014043923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38020132424782016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4748724755218025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8830098184616384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2186464119406477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41185806116281165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.390033142260958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4130263543009312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3020749880798523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.615005541030656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.012157484622203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2742843066083851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2059767177900953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3152775575314162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2048616646978999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12036227070694525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8427645221601934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5311695574210995, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38020132424782016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043708884944746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3893648038190711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3216083619972683, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38020132424782016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3667116573530589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.635589784961492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44070885952098793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6969076236309912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46964454141343337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7225032068538425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3216083619972683, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5654389689541017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9147008797935837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3536721964517686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.743494936183564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44784075054066225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05909534677959033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.267285115811426, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7735282546362103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.290340841951224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2904932915446162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7341616365184815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0862906008457638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.814884270303654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8867377022377807, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3391133885676104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7479362438683532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1293182275071362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5311695574210995, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2998544549866629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.635589784961492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7318517931198109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3848404827909774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7225032068538425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7657682641626768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3536721964517686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1644525969326724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.393226056598874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11225261843779255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8993957142935487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1427815462011632, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6150020466504607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4626607385761865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9147008797935837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7514200157569062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44784075054066225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05909534677959033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.447778043122277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9424323476055287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3536721964517686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.743494936183564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.378947356788221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4293081058742262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.267285115811426, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7316940582452196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3391133885676104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0892862777816969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7479362438683532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2904932915446162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4406432456182072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5311695574210995, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2891823196602004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2714003287439741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6368341352512809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8872666936034802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2299186318234971, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9124950312718885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7735282546362103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9147008797935837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.395833198038871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19815567087612773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7274381842881528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.447778043122277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912982629880879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3536721964517686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.743494936183564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1175779297350767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2664477548773507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33870890903009876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.267285115811426, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7956134812795366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.701726026793313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.467785057970461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6467963383397357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1585839746652755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0653233675382148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.48579112985308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.51966651892666, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9785748126973678, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.085101665205996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25543563083783766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4400626459745371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7493745854234874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1470126375716867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.022249739933389412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.578412633999696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.764313713460409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.185964270147543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.634413419984351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.21699189792329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22448710474400935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.677459536301498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0046704165999472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.604160334747853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7670264478810722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4995208058165649, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7838204925737773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1082469451853347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8162950815929111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5386230975705348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.500701031089973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5210419053125805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8449179479341737, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17353206262106302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16767934557297115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2804728976885587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9574336144087878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3432503498951385, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1279416093700487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.865082376553251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3217840903359375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5321576548476354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3902261941423117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0029660874952970318, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.082609972357958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7668893976787423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6649023361761828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14737727162437034, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10779103290509084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.615202461900528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.883137072971798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4487234609497528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3869241820490874, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.287571797165134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2944236705941246, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6235286212142656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.098637196250618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5650846189370897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.439026539719119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.204058619093051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.466560705882288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.190587416401127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29051806750499215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.944824531743147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7592646420058631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.026972762001476275, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0076892020156980045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8364712294542426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22703085861843553, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7722328033036385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.588423550705766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3404354352683916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.292498536251521, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9453357091001775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21437321602536763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4241986235220878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4871366891082487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.816107357969366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6942790741684952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0441059418369982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.027222091632589374, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5734566589316026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9766674535622698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5408448539771298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5305455278421851, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.545585351581102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9693143344317967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5234789319457185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6169361947101127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32177238590243556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.320369715430074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.005007860116864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01753196144785707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1450664250526503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.327929784879006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11737693921432762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.408824040865448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5766218572420996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0781646889065866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4316765018721145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7702736085057867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6542443486905801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3935685298137356, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5198006605767627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2672795480480227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8930662093189727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6160407057266395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9222089246404352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9843001173483391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0941539884705973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8860796810791943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.962228920783538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7497331697938718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.242390684263585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9910223880114205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3347540989155438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9496392374523124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7382993318924953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.138430167415716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7094518799003429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6527525044635052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8958919740484781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9857037818262715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.1882672416975595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.099953162476061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2972368165264388, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2518590397007288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5299733274220657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9553440447881636, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.734258180039991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0186607374432044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.575098431838777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0442189529372703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6110513537381524, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.93063418568411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.1189136859761435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1880979578556636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1110142859803869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6968905048017419, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.3121628572094615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16020379802138685, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3999300544909563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7099266040316756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7295590613983991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8121948242800507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32385517538296005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7144169748619278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.484357024286153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4252160006652203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06469779763887051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.075602241517496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03939378374281566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6982795120214467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.09384155216177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.020769727208073352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35872833014501126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20674640249806675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.535724230710789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29745312833408066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7956504131055289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9825147810389683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7057926840508036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1969407061892867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.453727260738868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5170640520228735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7261081719305778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.778032760883221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6794113551160366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8490813750711592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.869509042705043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10002, 10004, 10005, 10006, 10008, 10011, 10015, 10017, 10018, 10019, 10020, 10021, 10023, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9926
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.08206006681649725, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.930563860754261, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.20918425017847309, enabled: true}
  - id: 28
    best_fitness: 10
    last_improved: 83
    created: 81
    members: [10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046]
    representative:
      id: 9988
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.43677900290431065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6605186310113157, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6662582824174896, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6822553992183333, enabled: true}
  - id: 37
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10000, 10001, 10003, 10007, 10009, 10010, 10012, 10013, 10014, 10016, 10022]
    representative:
      id: 10000
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.899312419675346, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6560820570757863, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 454
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7870498339806433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4980904701632968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0751414148236227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4582981000291668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0250765404844115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8135625522024099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05233403038330464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9334583143358572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8733959523153118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4462341427302648, enabled: true}
history:
  - [0, 7.53880945178501, 0.13728207377037682, 0.8306153569235436, 0, 93, 1, 6, 10, 0]
  - [1, 7.53880945178501, 0.1546872073938183, 0.8241908909799092, 0, 100, 1, 6, 10, 0]
  - [2, 8.484733244378376, 0.6818900071535415, 1.567696194556361, 0, 292, 1, 6, 10, 0]
  - [3, 9.188629305582104, 1.4745180824423343, 2.21905262801363, 0, 350, 1, 6, 10, 0]
  - [4, 10, 1.9920982066597994, 2.680164445945755, 0, 454, 1, 6, 10, 0]
  - [5, 10, 2.076197395250803, 2.5093503653817426, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.9756107667624647, 2.462770759449106, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.440333853833043, 2.6709803652418085, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.204059713927986, 2.3802445116179096, 0, 800, 2, 6, 10, 0]
  - [9, 10, 2.6998415497180206, 2.521959821958786, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.5493221383477005, 2.5187477024097773, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 1.8994154504111853, 2.5743100689392806, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.3369364501591887, 2.53544433092758, 0, 1200, 2, 6, 10.01, 0.01]
  - [13, 10, 2.1502825367152854, 2.4115869814084765, 0, 1300, 2, 6, 9.93, 0.03]
  - [14, 10, 3.0466349314613366, 2.8743351723653565, 0, 1400, 2, 6, 9.85, 0.02]
  - [15, 10, 2.2893236362182177, 2.6238271612623008, 0, 1500, 3, 6, 9.56, 0]
  - [16, 10, 2.359117852267034, 2.6899189243379786, 0, 1600, 3, 6, 9.57, 0]
  - [17, 10, 2.4055856861502947, 2.978208154642161, 0, 1700, 2, 6, 9.22, 0]
  - [18, 10, 2.091062254602189, 2.854165548952677, 0, 1800, 2, 6, 9.32, 0]
  - [19, 10, 2.24983352690305, 2.5476543794874638, 0, 1900, 4, 6, 9.28, 0]
  - [20, 10, 2.2302755701962083, 2.3742338426221936, 0, 2000, 3, 6, 9.47, 0]
  - [21, 10, 2.1537281969216253, 2.5170285990071184, 0, 2100, 4, 6, 9.4, 0]
  - [22, 10, 2.6581497090641624, 2.795256129208347, 0, 2200, 3, 6, 9.54, 0]
  - [23, 10, 2.004118508289139, 2.6428638836339946, 0, 2300, 4, 6, 9.33, 0]
  - [24, 10, 2.3995789007218846, 2.6920763423550724, 0, 2400, 4, 6, 9.42, 0]
  - [25, 10, 2.570265028982943, 3.0292420865268372, 0, 2500, 3, 6, 9.36, 0]
  - [26, 10, 2.2369538131781366, 2.5718193153439484, 0, 2600, 3, 6, 9.75, 0]
  - [27, 10, 3.2537981213230633, 3.3078287838367944, 0, 2700, 3, 6, 9.77, 0]
  - [28, 10, 3.079586172160467, 3.238006352065164, 0, 2800, 3, 6, 9.85, 0]
  - [29, 10, 2.4203954370075365, 3.0563932384801413, 0, 2900, 3, 6, 9.97, 0]
  - [30, 10, 2.997675848683718, 3.2024507343278974, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 2.964435709896559, 3.4458989220332055, 0, 3100, 1, 6, 10.01, 0.01]
  - [32, 10, 3.069730731069322, 3.3183795133662066, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 2.687815399501009, 2.9876148043500637, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 2.4196902078204636, 2.742857520961824, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 2.1731880918848634, 2.7260446122377675, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 2.489348620185139, 3.168242681643137, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 2.46507198037358, 2.3844644822803827, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 2.240442118722782, 2.569550758944247, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 2.3613159321325905, 2.785937354900203, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.7566001030393052, 2.291251658011816, 0, 4000, 1, 6, 10.01, 0.01]
  - [41, 10, 2.1543526717370893, 2.427346409767703, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 2.2424475907967576, 2.8139554610052473, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 2.594674377816422, 2.971927545864521, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 2.3029951950175143, 2.881359725890954, 0, 4400, 3, 6, 10, 0]
  - [45, 10, 2.4703111252077252, 2.916432121890365, 0, 4500, 2, 6, 10, 0]
  - [46, 10, 2.0374106144997577, 2.5151645215015246, 0, 4600, 2, 6, 10.01, 0.01]
  - [47, 10, 2.2801646581066604, 2.2905169925476816, 0, 4700, 2, 6, 10, 0]
  - [48, 10, 2.358733569114944, 2.568073859935624, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 2.7598443517812354, 2.931178063373268, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 2.601032775549795, 2.9084526416414658, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 2.5184878340085124, 2.5211156029699424, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 2.4659631067884984, 2.752868187389092, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 2.6225083398158398, 3.033816638081481, 0, 5300, 2, 6, 10, 0]
  - [54, 10, 2.533538043124641, 2.8536792662489856, 0, 5400, 3, 6, 10, 0]
  - [55, 10, 2.174717178223493, 2.697017325371277, 0, 5500, 2, 6, 10, 0]
  - [56, 10, 2.2768463360146054, 2.3844056217887535, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 2.415966830320483, 2.7683698764488844, 0, 5705, 2, 6, 10, 0]
  - [58, 10, 2.3946083352352487, 2.9374853591674355, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 2.2229299062973213, 2.950160840467082, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 2.254188746808564, 2.716710236771306, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 2.564365424807724, 3.057822195579133, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 2.522576141070814, 2.9646742551613134, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 2.323000411648272, 2.9089052240692155, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 2.395992477921409, 2.7353147402641618, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 2.827375060607533, 3.2520530203357274, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 2.1742304764543046, 2.8312748549468894, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 2.5927763332537155, 3.1198795087241247, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 2.872915161239793, 3.298797165083188, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.642589213800127, 3.173616609438086, 0, 6900, 2, 6, 10.01, 0.01]
  - [70, 10, 2.777138763001343, 2.951326224376616, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 2.9506892289589968, 3.1976524393530106, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 2.2521425961385364, 2.9475449038178105, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 2.377375294192677, 2.9859636038992456, 0, 7300, 4, 6, 10, 0]
  - [74, 10, 2.179387369810539, 2.7054648356128617, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 2.34000020031318, 3.016122694103335, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 2.774591490308843, 3.24822253643984, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 2.5033759384122036, 2.9766867892602122, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 2.012954405941099, 2.7240115094332586, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 1.870862434244787, 2.272821533372601, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 2.1415570049215833, 2.6947746156164913, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 1.9464267670410575, 2.599986618537723, 0, 8100, 3, 6, 10, 0]
  - [82, 10, 2.4057723538458795, 2.6492603443636917, 0, 8200, 4, 6, 10, 0]
  - [83, 10, 2.361953657012611, 2.7589947497211256, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 2.3719245454917184, 2.862163744311923, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 2.9044618879653155, 3.3856370181023476, 0, 8500, 3, 6, 10, 0]
  - [86, 10, 2.804257698268425, 3.3875394684007945, 0, 8600, 2, 6, 10.01, 0.01]
  - [87, 10, 2.6609489680595213, 3.388298226345013, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 3.505089660898217, 3.5780820212678717, 0, 8800, 4, 6, 10, 0]
  - [89, 10, 3.5558298537913604, 3.82262774477487, 0, 8900, 4, 6, 10, 0]
  - [90, 10, 3.1914876610427534, 3.960291985283095, 0, 9000, 4, 6, 10, 0]
  - [91, 10, 2.9847739038576435, 3.532468048787177, 0, 9100, 5, 6, 10.01, 0.01]
  - [92, 10, 3.271752334498068, 3.7434466937041675, 0, 9200, 5, 6, 10, 0]
  - [93, 10, 3.61391077146213, 4.036379077862982, 0, 9300, 4, 6, 10.01, 0.01]
  - [94, 10, 3.594701425423878, 3.612485004938767, 0, 9400, 4, 6, 10, 0]
  - [95, 10, 3.207837246163134, 3.5865630344378445, 0, 9500, 4, 6, 10, 0]
  - [96, 10, 3.7242866008037105, 3.735019624416558, 0, 9600, 3, 6, 10, 0]
  - [97, 10, 3.682619699571077, 3.447255827240378, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 3.378673893266111, 3.7098705430653287, 0, 9800, 3, 6, 10, 0]
  - [99, 10, 2.707271434092661, 3.5439422877491915, 0, 9900, 4, 6, 10, 0]
# checksum fnv1a64 7815ed686df5f5c1
