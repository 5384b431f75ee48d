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

rng: 1096601155337401078 1433063208665575639 5881368847183799235 17671569739032942412 3432925601647483786 15215136551419476468 12317561246831343662 899125151830855718 8743985696711248477 18205363635082873997 11265081024228209699 1810490027303065410 15023014463698934361 6995935815108555775 7950210537485238191 8951778021404931999 9736630670965338258 7565477706544333934 4918512029399956321 12082485982444288022 304072161504216481 3388427323046449150 9104409849006432605 16409922867143765790 4290177534592357062 6848819251651796831 12354559728232038805 17824548072533695528 15619246561036560630 431479867181262074 12734717505249908293 1509109855010099281 12957226874162959813 9739652698060821748 14591167876546583034 15697630462331833507 13755150748804376670 1360481218155652529 2527369442504231653 14411382590811668743 865460381701006138 5387297233481277812 3475932102152351204 4294754433183646176 6814786868513941745 18234302200572292525 15067967887016719430 14929578210789448474 12717703630418363813 16785442941353782913 8407419887230878710 15048255673112310556 15908892698791725233 2870111171525074171 2325716276694583074 5061070111367403505 8570474746771683568 8500992292664147240 12760015098078808710 5675686675583842865 3112356664145016470 2849026087612858606 10695628843161191648 2968012165842512458 638834484702303278 15959108853624053879 16009527967394424636 5683380260388738802 11556901851304288395 18189216035958482681 5779580977622095109 1520524230660543520 6641423443614666686 4672066353674633690 2176087691577574303 10444233886595239629 13787384126940213847 6787612750515001229 7456464438290576044 7647088674243963188 15149736717060012567 16941453945802627459 7566790128796025492 4041638473498789884 9465346657575102934 5872922479087892113 13201583867617366781 18145315277290000221 13840370890268854225 2293947936958626423 1647361740193398284 15353893202167872298 6229606093771741378 4420031110971687907 15129864864525173159 15460800889989374704 17944372160967702853 3654445252531574771 2134411926734117250 11015174346576209537 14452468394516871082 12970470843831005458 10071050069200805595 10626285196941501479 211588994102222589 3737970735048861615 13988391207604072868 14941883444830451071 17379447594808047130 18049182174194921490 14681317920126570546 17717750365032189142 11238653508374547308 9380730097083107081 12969872113874358785 16489643860212991179 1501930166237971135 14616412689385859018 7482816223590144613 2642903136777582961 4696177130117489548 9051747556837183876 2708088917537229991 12723199810640398295 8791295924760882228 2178426515445541215 6160919577961752503 14588732054416761077 5469993611379541522 17101512619696476663 16949097610453190237 11652091410678787156 7340677077819690129 13327588571580554111 14390138060923257866 3498269677429927175 15721669299068474688 15995195127853309890 5531514840170395854 10858096078629455030 8622129855595821655 7671959763469588744 4797841369992419916 12991682670001689820 9595694322891114586 7118647208393048383 11871800211349231376 17071497932975935915 2367292519585762206 16460739926104554576 18133031867338487342 13401238954222648585 14046530804311389792 4643071275304457432 3674622710990499463 165182060914531824 6268849246926968805 7723853571403597928 17560870152376428550 7990493830836462454 4238952754857629910 9756525340924508739 9222256527897185108 12283454182221734054 7020560362865733669 13513390923026462016 13500765213118337585 13842368937829665576 11901936393646924333 7802900639181644325 9545929610389773507 15707757512200770841 17852005484903090938 10751067735403246448 10614431790790831926 10508214928013119177 8894994961081332519 7959495863950308565 17888077454251841927 16875836822567460805 970339646360304757 15803395446266737446 3889407259601831412 17289293340640755597 11502597453985848289 6273738310643982280 13632708739346547716 14910713907438361879 3534821188686730631 7948191659164983130 8221210918416394557 8569404642840470945 14489171581974883616 3027679905435759268 13087584473476038649 939772124271101600 14379835229466880746 1382349574010967731 6857085899846971423 18244874202220759107 5896191841456945807 609408544113887530 17607544062854258070 7024582975860901522 8111390355742832862 14346360854392705024 4095918817370815777 5023352209567227846 18060311049783713690 11909011460969089378 18260830814685794350 9593280929904471477 530840567658025396 705473871213996568 947903013813879729 16061211293691982074 111868168236772859 11889273412935454952 7983027431717580553 11195988491169364114 18002353033108092747 1006055908830666083 6039083149155481832 4936236141215983037 12424490798759565665 865478549895884352 9951949786919302300 2582985291078808146 3278518132447865089 11036130691822145458 14709804759785552411 1779634824737689903 17764151316532666304 5451624808870511772 12480730823768452847 4197674715700151174 7826383955286221969 2994399724211045992 13894286955536792852 5854073428318192285 13291924382198074032 12896523743380874919 5156924132248489657 2582541464812006709 6202792955833199366 9247875480539590856 7635392994341878412 11534868847454636546 5350232496378351333 61047484038484439 11714995217230655303 3753008394729890919 3338407340313330001 6966318918090054246 5904570913672592690 3356508860618692737 4700218456392716138 8926884575352645633 871359401945631218 9518895086759101952 7471373406341215162 8727238873644316868 10413750551948028143 11693150008514742483 11968139774384856226 12315939867487670403 14462677867293276084 2994614641659687030 15224296394984832401 2181952104697956271 17990719923435240209 234986101164038956 14254657253692251412 14099566635374484 17025088619828405348 16758248951860989938 4219901682673446637 2827180384057669110 18095168781799886018 6469107208811496555 4528735356963023105 9589456330787374372 9008898388318263105 18241729869583190732 8892017378384757860 12572129080423535652 9651910529531261019 4381222424433381868 16144198712647502248 2645094228683252472 15032539310679021304 11741160118036281739 18444994137890042835 3517963749288080982 2193271144008553066 18402757659708732495 6794149011492353301 6380848426692401022 16341949379836731633 2094244480737884315 12219168858925447082 4448154839593155193 13347048854708792874 234944748918568775 4990927429962482156 15385726875041030790 15119715396347318305 15877135082306676872 1357327872986517341 14706028752824210535 7430213878819395537 1917920333504332939 135
next_genome_id: 10100
next_species_id: 135
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 7, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27]]
  splits: [[1, 7, 11], [1, 8, 12], [3, 7, 9], [4, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.01599731061729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.408289737506013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6601347761981462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.356509367498168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9135382086500192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8026979871736781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111547974659512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4245430087866154, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7515163738092465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.408289737506013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7667014946577256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2994389300422258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9135382086500192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7917109300230796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8026979871736781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111547974659512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06973797580525465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8312408112005452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4245430087866154, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7515163738092465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7695019719889054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2404917226005564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8251230262098687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5296994459315021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0156760815254184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15901837525864737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33085674183076885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06526522208833355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13655806881758054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.911405794646579, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.816222151296586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.143952473107569, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.405182296249676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18761904221892106, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.01599731061729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9839772353558889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2041611103819836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0980089392117816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14904568113638003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0156760815254184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04440037594920637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9135382086500192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8242671334323697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5795613654243947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1268596692216426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111547974659512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5123765097558055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41017419640717356, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3912710603957068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1753912770660278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2404917226005564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8251230262098687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5499301916682302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08819873216282259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.016166095851900875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19898502507965304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.911405794646579, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0621186769003392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9062149077728716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.405182296249676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18761904221892106, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433886732045841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4625907215810647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9328614888681899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4713720342572143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.53461313060261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8748958586567281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9089051340719552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.400263689373559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.667840366032216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17765647973382254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3448877395748844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1530693266360976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9362870773791505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0725570411812995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4625907215810647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32488843349350194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4238549023836451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.818285184016654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8748958586567281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9089051340719552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8676409422891265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.667840366032216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17765647973382254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1218068966182394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3448877395748844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.356135290886242, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1530693266360976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024085674014001413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3442098659575261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4698887564859489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.662406848418122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5738446225646039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7125283109057872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.501711055424042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367765360176687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8404701599489113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04366990413242122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4087475502603137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0715873374786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0847097125002976, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5549463713209513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43156126083661556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4147736716782653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8788251315909226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0898493058169478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3740768278479474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25992489387349094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6063392673470185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0715873374786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4979182839963419, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433886732045841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9328614888681899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19290849035638064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9089051340719552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1342736739242998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.667840366032216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04366990413242122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.699120372238603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1678645920933672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.748660304003899, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1530693266360976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9362870773791505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433886732045841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4625907215810647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9328614888681899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.372768679739268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8085683441549275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.53461313060261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1332568965904193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1072297205626054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.400263689373559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8197924323122765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17765647973382254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3448877395748844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.013694954255683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1141629448006174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3821066735994605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.382162605649968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7528356279721258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8788251315909226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0898493058169478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8404701599489113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6425453573606765, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4087475502603137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0715873374786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0847097125002976, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1440657194904755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9253675057947561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34005088575544307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7386030120673878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1499898214576851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0898493058169478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39080199188053555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04366990413242122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5313104683091603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4087475502603137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47457547773456876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9364911591173646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0847097125002976, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0153015223015487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8904637895528478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6511427565931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21349738125170775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8788251315909226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0898493058169478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8404701599489113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04366990413242122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9569371543899727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.60814133203034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8450990922664308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5171396179683677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0847097125002976, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433886732045841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1198579692519215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17854702313659043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1545527163718687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9089051340719552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0898493058169478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9740827547272853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15135590541510324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5905161228015302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3448877395748844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9362870773791505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433886732045841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4625907215810647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9328614888681899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.53461313060261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44434355931526226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21265863779324556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.170301723293137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.400263689373559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8122530016309586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9466430079265102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4087475502603137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5412408213294146, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1440657194904755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33784819681987455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8788251315909226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0898493058169478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8404701599489113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04366990413242122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4087475502603137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0715873374786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.248904543519805, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433886732045841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4625907215810647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9328614888681899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4713720342572143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0627485133274899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.53461313060261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8748958586567281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.340337238486463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.400263689373559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.667840366032216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17765647973382254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2379511432838137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.14366358299554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1530693266360976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.621132282645456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1440657194904755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4713720342572143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8748958586567281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9089051340719552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8404701599489113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28893672697389916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17765647973382254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3448877395748844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1530693266360976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3704720808201962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19437761409764176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0847097125002976, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1440657194904755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1982937887754716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.67867972419149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9093720724948211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6686183414779403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8581184125855423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8404701599489113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22838586222598267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.59360599039816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.006074276667882, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0715873374786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29244701480508506, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0847097125002976, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4654451123562988, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1320475574680025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3689670141127164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8788251315909226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0898493058169478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9699870297274352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2291428570889242, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04366990413242122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4087475502603137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0715873374786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0847097125002976, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433886732045841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4625907215810647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9328614888681899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3597548665232925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.53461313060261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8748958586567281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9255480560576126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.400263689373559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.667840366032216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17765647973382254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3448877395748844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7438568750728165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2311778564667943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9157953781314899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4578590945805385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.058884416939731565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.578001120067265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9157953781314899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4578590945805385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0778946098104618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653328226435304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5036217477846067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39859673210785174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3963351193705043, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4879376642923604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7922365493325825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3888826796289696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18876915548065146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0503972513221385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8253810964761354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7030275436552367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8870279835555532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1580213617785882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46281413831680196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5500862924561714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9622158798086287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0680085241449926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8238895056521333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6701828936477986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4795053379341643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2092117850183515, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0040031208088442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.135164626968262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8825944307402804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18876915548065146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.437438547217826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.896583192721034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.250743624645329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7571827709403577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8965951155078695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.058884416939731565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6417547705835793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4205824434805534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15295846878715302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6537056286799393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.052974161022827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7809658267360269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4699206874337443, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0108804747882587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9973077067496225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5307710090486397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18876915548065146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0503972513221385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5511754795063346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8227247399218816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.250743624645329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8870279835555532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7746972733166945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5500862924561714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4205824434805534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.086677789674306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5518911691745838, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0751129765710652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4699206874337443, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4879376642923604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7922365493325825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30600624713629404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18876915548065146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3078273769605119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8740586569879505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.250743624645329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8870279835555532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18670456981343397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2170960366027517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.027110760334193795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5298444073767568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0680085241449926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2938467327554607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8391071300411306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6145088554989324, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8551622456419363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7922365493325825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04116221762917116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18876915548065146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0503972513221385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8740586569879505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8346992063252623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5520013675263318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5838519407464164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7746972733166945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5500862924561714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8638644650841365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0680085241449926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9327741590335694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8391071300411306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.420749626706863, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9157953781314899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4578590945805385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8825944307402804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17391172963669588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.437438547217826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1953299038800067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.862263294803258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8965951155078695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5988608742246615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3021904502157646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8018670139521112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5039850467990777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.700913492615342, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9157953781314899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4578590945805385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8825944307402804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1953299038800067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.862263294803258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6491855970503292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5988608742246615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.578001120067265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.303471428706706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2591391172681818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4009268660888393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7948058678384399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7809658267360269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.37424538898633, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9201725356279091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.196490073621026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6852854841803512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7922435916288715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.626007698848647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21564201922363285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2510432828708278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8648143262382664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8684928747625236, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18226112671994632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5657470931740982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5579321002079873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15838733892076717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36180391694518205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0626993963882112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.131016864830818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03648149267511708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8620484279157994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5699615910873377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1038852700785182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3853729792127916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.535853562219943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2872366615710797, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8655045533609614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02043147602033335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8044381238066849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3810359462986166, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18226112671994632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4638839413592575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15838733892076717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0626993963882112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.131016864830818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3630498986560511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4378066316049667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.608190875080696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8727902251825372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2375265879328137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0345545607241222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3491156452090445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.960594116110327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005243987025938757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3810359462986166, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3756710505346743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.196490073621026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.376919078920042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0137338615250693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6852854841803512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6398269627830955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.55981991982454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8727902251825372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.028210387825312155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4700589998778828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8286437221468144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3810359462986166, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9201725356279091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.196490073621026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6852854841803512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.752668221144388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10823540031301115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4278736409154584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.638627380559619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3737391594837187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8648143262382664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8684928747625236, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18226112671994632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2074973976210277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15838733892076717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0626993963882112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.131016864830818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3630498986560511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7922435916288715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9171493070060792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16735084118393023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2510432828708278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7138006259069605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5733077575593364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7406000106522865, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18226112671994632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2074973976210277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15838733892076717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29300171048449736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6852854841803512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3630498986560511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9116751154479181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.382998315193402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1711303931994164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1059761902241552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4665990517614731, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8684928747625236, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.613290815613372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0037010978800147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03976541686923944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0626993963882112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.131016864830818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01841042135110882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.762854861353222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1952559862606793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3853729792127916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07230600487435307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6753706595966722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02043147602033335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4027145053923498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08525626551358317, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08732349051595548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.946538416924135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5579321002079873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03976541686923944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25827189201627077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.131016864830818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3630498986560511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8620484279157994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3181227285979618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8462841934603121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5699615910873377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5600342116489715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3681849623258411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.535853562219943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45725689487980803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7908388935093045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02043147602033335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005243987025938757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05008567338850452, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4992918826496543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09162641128148696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01424497153270382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3324331415822955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42965499209461855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5002399394338332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.224136934147743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.523148080961801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.678157406350236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.006001570203675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6300219725369551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.909632139845938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.430813578911044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166169362788736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.616393615780256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.224343797871839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5443110255346812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5002399394338332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19027669714539397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.0909490297221076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.430813578911044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32944879798594817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.616393615780256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12993248853873707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.312574561037753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5002399394338332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5810748394733825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7860864163730863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9001974989155819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.642284673967939, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.430813578911044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166169362788736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7821669874650251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12504374363334542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1499830679391192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.284896078614619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5069488025945807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9886434364931664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.013760254781963521, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5276939599155925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4581262665825012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7635070293651665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.064365093850001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9429896483744757, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22718059334384255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01543827623742905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.686914620306414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1991098698915743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4096459023630534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15551417286919667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3270391258688536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3302037548352295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5002399394338332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5243934514349604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8539422021025077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4638730436918888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.013760254781963521, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4573602561024325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.616393615780256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4754936807305523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5945941635899028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.322851923825334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5002399394338332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.523148080961801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9001974989155819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7605512744282703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.430813578911044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166169362788736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.058283743058735, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.616393615780256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.056909751753354776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3763722600293401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5002399394338332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38885493899049284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.523148080961801, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9428483775076495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7605512744282703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.430813578911044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166169362788736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.605003586663037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6731547122500277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.73314400899565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2725944594124887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5002399394338332, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5933877002041716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6585376003722025, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5989191993315743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29036332828823563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9560302066078693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3168907540672636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.691949015107833, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2496606753066484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9251553216405041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5569881206830278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8480756019085007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2922748271201754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36379166722254797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9061014704574336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3195996063788864, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5892402753078347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013091723158498658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7178590772524536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.538778859054998, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18992946512588627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9001974989155819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7605512744282703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5664582605164592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.430813578911044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6024649879138715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8596137345835708, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307975099749424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.616393615780256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2640568605869005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5177496079361924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.035638094413805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07717676522990008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9001974989155819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3846832812152607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43135266898554026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9734702823470687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9384786695786043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.034005419194717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5221444184698519, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0066799564871656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6419182445625966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5582724842015518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.252760872349958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933190726555176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9734702823470687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15331413285736595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47838668195269507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5423272630134738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4004443652268874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4881230410518174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7072434633351365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06239499164768214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17102987043708595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9609969804580614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7047610955615045, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8525314614315939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933190726555176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7385437873154834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8809672461489622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.503255127990137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5462904574402252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0066799564871656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6476131416109399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.024180372564316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5582724842015518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3961036653423222, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8020459195989826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6288253460858724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9734702823470687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3311275563801126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3753431220719028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4828215138580658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5841029387839016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05181891576536435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9775870785880076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8150286951001533, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17102987043708595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3030108943566137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3983767485539529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1067304944093943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8184304767942268, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933190726555176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5561263146270159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8809672461489622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3408456768059325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.576231079251439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9448379622258883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2331779400528453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.841378400820909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5295616656292437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5582724842015518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3961036653423222, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2040970883975817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933190726555176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0488440163464272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.189997391676557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7737993940707932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.313336615089814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.063732230134993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45880467200294106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4592849240910042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2748683128848843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17102987043708595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5424876458569177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5582724842015518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4277128808403427, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.47717398167102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5286168920631817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8715379090068257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8809672461489622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9384786695786043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.034005419194717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4544145351969175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45880467200294106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4592849240910042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0066799564871656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8314080422235421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3961036653423222, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45448830428051157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2177524835910525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7385437873154834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8809672461489622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.710359018828157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45880467200294106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4592849240910042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8799589746290715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0066799564871656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9049167740892226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.024180372564316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5582724842015518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3961036653423222, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3754537528391334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.377180300869394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6652479998646206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3753431220719028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4828215138580658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5311605051353405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2723718187583887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27585828541076785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4881230410518174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8152528196272635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25223134683982507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17102987043708595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3030108943566137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40690911077275027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1649432984546033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1185012912931067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3212112970279346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29645673653537763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2225541297223037, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.617622165426399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40690911077275027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1649432984546033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5867975808618908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.478074977302579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1185012912931067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6004021336823904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9299765081157947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3212112970279346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29645673653537763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2328154758887986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.933750731500886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5536162404683482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6379888167381318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1649432984546033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933214890431432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.572326091858063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3212112970279346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4979650674887315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.124147212536219, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2225541297223037, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1600357076911283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.617622165426399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33758285637025814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9433076564479759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7911856895229729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25538153808577313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.6505906381887656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3198765002477878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23404164467694788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.444135603917297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2032598683791192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4426554868787587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32738205515403207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40690911077275027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1649432984546033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1185012912931067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5444174706113152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29645673653537763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2225541297223037, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.617622165426399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.012610498850298746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.478074977302579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7820166987557431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7478133069342144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5959457822943353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1483476190020756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.444135603917297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5536162404683482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17755786187421962, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33758285637025814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7557033990854685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.477918984778263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7911856895229729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2807508593067274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2488337956590239, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2032598683791192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7550103398378327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.617622165426399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33758285637025814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1407438666582403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4094439933759889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7334700102850079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1333400422488722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2032598683791192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13245600194325247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33758285637025814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.912758208173393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7118282509016678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.658602648416202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7911856895229729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6678193690636257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7639700534324623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2032598683791192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6502879558566713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10555614456039886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05467853765318553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.280378166610297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1137664817379624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3926590076608134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.530730005396199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4328191849088148, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2032598683791192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10555614456039886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.196024251052947, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10485420802628687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.355081080246924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.984949615641037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420820053232922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9233364664009156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7200872854476763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0726210371247652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08243953394766951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5167350628603014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6948332131735121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2947353284315697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22077988517143754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8701593850731748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3349164480487767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8101097033217046, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2013534271289485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8897322790368469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.309698179831241, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8452426583662525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7674497419487962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2923286482712935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7727623377250854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.186226746715219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1651166365812205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4577313194603998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.041342050391095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5077008359215619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.112363862124072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7071580111886038, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7359296878621655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3821661408464285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48539017592275224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5715642003803107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3674795679831649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1181819088043374, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.06462399660606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.405947559757581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4260137462764506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7727623377250854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.186226746715219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059757537123602544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.901403987103445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5077008359215619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.112363862124072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7071580111886038, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7359296878621655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3821661408464285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17588506140621638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5715642003803107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2047163194559175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3207900718180312, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21809980071600088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.81750300017082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2923286482712935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7727623377250854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.186226746715219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07820189348266697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15789703730139965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12798153641244503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5077008359215619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.112363862124072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7071580111886038, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7528766391963246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7359296878621655, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3821661408464285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02806772769123085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5715642003803107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6488406132545044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3207900718180312, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.69465722040451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6708810583668318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4311904287846218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.31642228373893233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.70246195283213, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5459246588222484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2548882942730462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9393737955776975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2737800235710095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.580573096974799, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.834922284192812, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10964803845202435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5486757985296071, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3640833267115235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7597887067778162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7328210482985964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35845163130182867, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3733355091976116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.574184064302833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7405777185110962, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8362571554917778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1261058417532226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24075980334066083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5139750281700557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.246420130877608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3251694557744508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8349546987149608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5154077532486512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12284498408477224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34946739730593945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.640640329456849, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.83228561891677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9652811306107424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8631580969363505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4140212197616715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48106390467970883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3537955571235003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5903281721681914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.685995254052458, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20923755920268175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7337575534784324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4454621993767779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.060615897682751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6918157125642692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39040043896799226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04330427859922828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06209151463085538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2822090022573156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9780499483063316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8662381609367638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5767077425878764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2152202293400345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0526040800047307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03478336732445819, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5266587051728466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1811874045371877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6437326864635069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5360812442233507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2773228349547459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6504765134144566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7709863754298882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2617809416877923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7422643124286203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.632415956662542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8682867137492392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.383105139448614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9466978695139877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.726023282321473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5911286765437329, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3819547156748584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4834783040969872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9846642012573107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9898701142629016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4072533536705234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09082479958831702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4765187410891474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.933219598115308, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4487448573065106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.435536581575278, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3038773021362018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9290302584781822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1093466847858555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8663170528795396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3058640851274101, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33894888744052404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3883500077119979, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6095624592451894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0030896088958055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2879647621023382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.72426315045135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8431287125943712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8641662753327896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.610089356746956, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5677870273112549, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4262571616294055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9861993453774283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.198214402732564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3461923389354657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9550878037261908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5049870431174728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7328017859328746, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8157241918400598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.259316348716543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7804291788197572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8447809629827048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8899561432536944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20561317778326046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09048264673995327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5967214110816554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.610932701666054, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.073222644948839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6840672487190584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.037974857421706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.627532158767597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3033102076349923, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05383353259007423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8089344702016287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1814218939799968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2994561408628891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6025132341259765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9533484146432243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19430514374322705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9135050118924232, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6337091300104694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02015394906831769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9936338227612247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5646662820969137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9868433104970413, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1212181848904768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529367161710588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.442660013467274, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0385106175916845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31822731762124096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0488442371001747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.428790310281925, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3013384032160942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5810238272066948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7109473139716331, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4397264531931238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9558696631857706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.131110262834218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.01979109534783091, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39303436297527305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.172789272228093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.030792287910082816, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6835758979113566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9858962046735944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4554460200676117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8165200579952365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3848470878936796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.597838902429235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5388937490510889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8655899715260251, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40931405519187847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.884872865675101, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.517756607100413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05502879832593166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 7
    created: 0
    members: [10000, 10001, 10002, 10003, 10004]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7515163738092465, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7858942437127876, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7695019719889054, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.24576683115069953, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3736732148947673, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9001891741184056, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0129887700915827, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.19195470756188515, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5864006183603011, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5673961598289026, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.31045803879686407, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8026979871736781, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0621186769003392, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9525507251923424, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5120066334722421, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.41017419640717356, enabled: true}
  - id: 102
    best_fitness: 10
    last_improved: 98
    created: 80
    members: [10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021]
    representative:
      id: 9913
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1440657194904755, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6772108709262161, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8788251315909226, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0898493058169478, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8404701599489113, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.04366990413242122, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4087475502603137, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1997677464718228, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0715873374786415, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2078940539734183, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0847097125002976, enabled: true}
  - id: 111
    best_fitness: 9.588058416627504
    last_improved: 94
    created: 85
    members: [10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10095]
    representative:
      id: 9989
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.012610498850298746, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9255748925710007, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.11017480041545064, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.258939498802481, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.18204677007899128, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9032744464708788, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.244584614882147, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.0340504961390873, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 114
    best_fitness: 10
    last_improved: 93
    created: 87
    members: [10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039]
    representative:
      id: 9943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9201725356279091, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1267051821549965, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7229340825727365, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.131016864830818, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1514743249560375, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6735531386208835, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.28443162085060747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3853729792127916, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9096901916039573, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.995201437391563, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.005243987025938757, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3810359462986166, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 96
    created: 90
    members: [10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8853398145104198, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.865809868215256, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0564309297954273, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1934677837124674, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.022535686438933153, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.983133786322023, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.960126222930218, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19098397141466528, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1742067537751257, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.628712313165887, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9657666280148947, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.0341969974646235, enabled: true}
  - id: 120
    best_fitness: 9.65003870984764
    last_improved: 98
    created: 91
    members: [10054, 10056, 10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8608137313225575, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3345012531028524, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.34192386282784526, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.062118187272442, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2391537479470176, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2863365401815541, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6279985133203456, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.8152528196272635, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.8878022860571773, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 130
    best_fitness: 0.5424823100061673
    last_improved: 99
    created: 98
    members: [10073]
    representative:
      id: 9991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.10485420802628687, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0363074221855446, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9233364664009156, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.356509367498168, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.0726210371247652, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5167350628603014, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7768148330998115, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7266528224607967, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.48651577013426783, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.042118780712538606, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.096524169113561, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.0600668563240776, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2218713007848483, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.213867388306971, enabled: true}
  - id: 132
    best_fitness: 1.4574442935617933
    last_improved: 99
    created: 99
    members: [10074, 10075, 10076]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8452426583662525, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.0962766567757978, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0337826101468823, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.0760176460258455, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.059757537123602544, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3350910635682185, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5077008359215619, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.112363862124072, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.48559980450077134, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4844839935257554, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7359296878621655, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.225142565764221, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.259388807306617, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5715642003803107, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.618313922803348, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6488406132545044, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.20843662038581, enabled: true}
  - id: 133
    best_fitness: 6.751606492250157
    last_improved: 99
    created: 99
    members: [10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10096, 10097, 10098, 10099]
    representative:
      id: 9928
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.014500861919825248, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.03635227655347249, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.858584453400832, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6315963371840272, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8448520327495047, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7711987129105946, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.420469809750214, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.3895422650962193, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.661115349599646, enabled: true}
  - id: 134
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10055]
    representative:
      id: 10055
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.252760872349958, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3933190726555176, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9734702823470687, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.15331413285736595, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.47838668195269507, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5423272630134738, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4004443652268874, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4881230410518174, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.7072434633351365, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.06239499164768214, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.17102987043708595, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9609969804580614, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7047610955615045, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 530
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4151667353410424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29093070622402395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3716328604105885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27803119182304886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2413002877637811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4011372655498926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.028499725820893218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41801134140173324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9135382086500192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3708735018264544, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.920321972212716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8359678517389197, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5877792857003328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9375231677305886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9339071683960296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4775308929440951, enabled: true}
history:
  - [0, 1.4388341306421883, 0.019723160016402463, 0.1521779508311961, 0, 80, 4, 6, 20, 0]
  - [1, 6.8678729033155275, 0.30503660569469054, 1.0757869787735361, 0, 113, 7, 6, 20, 0]
  - [2, 8.32894891315426, 1.25962092016553, 1.7288488101728472, 0, 289, 5, 6, 20, 0]
  - [3, 8.32894891315426, 1.3730862411500206, 1.9362575016998727, 0, 300, 5, 6, 20, 0]
  - [4, 9.98169343565559, 1.890619579505569, 2.370806709276087, 0, 416, 3, 6, 20, 0]
  - [5, 10, 2.3195737756985513, 2.6645738256592324, 0, 530, 5, 6, 20, 0]
  - [6, 10, 1.9879248709351907, 2.7452278811260653, 0, 624, 5, 6, 20, 0]
  - [7, 10, 1.9047221201964855, 2.895981568423029, 0, 730, 4, 6, 20, 0]
  - [8, 10, 1.9753924614655716, 2.6987438390809375, 0, 800, 6, 6, 20, 0]
  - [9, 10, 2.3844388865366475, 3.1049220818795265, 0, 900, 3, 6, 20, 0]
  - [10, 10, 2.8037059823594688, 3.06313881201224, 0, 1000, 3, 6, 20, 0]
  - [11, 10, 2.1577264363014916, 3.1269123879403042, 0, 1100, 5, 6, 20, 0]
  - [12, 10, 2.7500808408721316, 3.363186427560068, 0, 1200, 5, 6, 20, 0]
  - [13, 10, 2.4970045884956726, 3.124462303429441, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 2.1735203590437946, 2.7052399236038545, 0, 1400, 7, 6, 20, 0]
  - [15, 10, 2.580717824870344, 2.8320716172367684, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 2.975713739664515, 3.410865863238678, 0, 1600, 7, 6, 20, 0]
  - [17, 10, 2.3127223134515793, 2.92887203265922, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 2.7083749752296327, 3.188175140374487, 0, 1800, 8, 6, 20.01, 0.01]
  - [19, 10, 2.4456316968543077, 3.2890736514654244, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 2.9546511010561107, 3.5351367993768723, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 2.7575637160160165, 3.49745269279453, 0, 2100, 9, 6, 20, 0]
  - [22, 10, 3.005008566889399, 3.373678813219575, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 2.3894085267671237, 3.2718767828259363, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 2.3859345246200325, 3.1414603278642033, 0, 2400, 4, 6, 20, 0]
  - [25, 10, 3.1899402429714288, 3.559654141143335, 0, 2500, 3, 6, 20, 0]
  - [26, 10, 2.60627361774181, 3.4088855211187385, 0, 2600, 3, 6, 20, 0]
  - [27, 10, 2.961782900683383, 3.621123825778324, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 2.596639742982796, 3.4745671637896973, 0, 2800, 4, 6, 20.01, 0.01]
  - [29, 10, 2.859011803705676, 3.2800105956453436, 0, 2900, 6, 6, 20, 0.04]
  - [30, 10, 2.4608990591748463, 3.275775597698823, 0, 3000, 6, 6, 20.02, 0.06]
  - [31, 10, 2.691253258186049, 2.9986099216328364, 0, 3100, 6, 6, 20.03, 0.04]
  - [32, 10, 2.4156578975168137, 3.134392972177376, 0, 3200, 6, 6, 19.97, 0.03]
  - [33, 10, 2.678786774335174, 3.0609866174636324, 0, 3300, 10, 6, 20.01, 0.02]
  - [34, 10, 2.044246526471697, 2.947683884298917, 0, 3400, 13, 6, 19.99, 0]
  - [35, 10, 2.4208712052014607, 3.290561873182737, 0, 3500, 12, 6, 20, 0]
  - [36, 10, 2.2561303704368534, 2.984700359268112, 0, 3600, 11, 6, 20, 0]
  - [37, 10, 2.9266015518470745, 3.4066453342704035, 0, 3700, 11, 6, 20, 0]
  - [38, 10, 2.368848721199466, 3.095661280763267, 0, 3800, 14, 6, 20, 0]
  - [39, 10, 2.752879560627838, 3.093124087909652, 0, 3900, 13, 6, 20, 0]
  - [40, 10, 2.9348524898426644, 3.355601067141944, 0, 4000, 13, 6, 20, 0]
  - [41, 10, 3.0519672494207217, 3.318512965412408, 0, 4100, 13, 6, 20, 0]
  - [42, 10, 2.3993036020801144, 3.062994906403275, 0, 4200, 11, 6, 20, 0]
  - [43, 10, 2.676309977440293, 3.1184681916741184, 0, 4300, 14, 6, 20, 0]
  - [44, 10, 2.378298722822278, 3.000369462093524, 0, 4400, 10, 6, 20, 0]
  - [45, 10, 3.042194116891153, 3.161738666045996, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 2.8715760916848843, 3.2007415726533313, 0, 4600, 12, 6, 20, 0]
  - [47, 10, 3.3737881359379913, 3.518480719412946, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 3.0964591739755423, 3.5424961865454567, 0, 4800, 11, 6, 20, 0]
  - [49, 10, 2.5934085252277526, 3.1954621049616705, 0, 4900, 10, 6, 20, 0]
  - [50, 10, 2.40840254057705, 3.1067245956015417, 0, 5000, 9, 6, 20, 0]
  - [51, 10, 2.8234932217025523, 3.0612873871436084, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 3.012803474726752, 3.1485510701690216, 0, 5200, 9, 6, 20, 0]
  - [53, 10, 2.5717471554454, 3.1997648433037957, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 3.4692681538867607, 3.594345584309641, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 2.8910241964121006, 3.5036870814485486, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 2.9938290824801714, 3.495764051735283, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 3.1294268889974064, 3.505603265067841, 0, 5700, 14, 6, 20, 0]
  - [58, 10, 3.193311603534478, 3.5646339774073645, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 2.788207448806848, 3.2529316767193666, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 2.8579207966768894, 3.5510200525650797, 0, 6000, 10, 6, 20, 0]
  - [61, 10, 2.5460604940553946, 3.329105274035721, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 2.9489970159134793, 3.264373218079421, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 3.2665271224904546, 3.2617427446326466, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 3.104223139677058, 3.4168354754532784, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 2.77327451610639, 3.1814311586689463, 0, 6500, 10, 6, 20, 0]
  - [66, 10, 3.4953308723358156, 3.482953225532958, 0, 6600, 12, 6, 20, 0]
  - [67, 10, 3.523063449300538, 3.607386364377229, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 3.190061495188762, 3.4759071591440196, 0, 6800, 12, 6, 20, 0]
  - [69, 10, 3.833360973202407, 3.87228724933764, 0, 6900, 12, 6, 20, 0]
  - [70, 10, 3.4095055292220913, 3.6148566001821867, 0, 7000, 11, 6, 20, 0]
  - [71, 10, 4.057623904231159, 3.737221411515884, 0, 7100, 11, 6, 20, 0]
  - [72, 10, 3.378076275469423, 3.680406930578812, 0, 7200, 12, 6, 20, 0]
  - [73, 10, 3.2573518140226696, 3.7220255806007216, 0, 7300, 12, 6, 20, 0]
  - [74, 10, 3.8849342306544044, 3.9605470622942662, 0, 7400, 13, 6, 20, 0]
  - [75, 10, 4.090603871507442, 3.932344667326243, 0, 7500, 13, 6, 20, 0]
  - [76, 10, 3.2410756368578393, 3.7172188525106398, 0, 7600, 16, 6, 20, 0]
  - [77, 10, 3.5692655276720195, 3.688717032512802, 0, 7700, 14, 6, 20, 0]
  - [78, 10, 2.898047736560774, 3.50404174751196, 0, 7801, 15, 6, 20, 0]
  - [79, 10, 3.1145506002279517, 3.4189637675954625, 0, 7900, 13, 6, 20, 0]
  - [80, 10, 3.0951896426168712, 3.5668664042462472, 0, 8000, 14, 6, 20, 0]
  - [81, 10, 3.922296617173189, 3.741486250868052, 0, 8100, 14, 6, 20, 0]
  - [82, 10, 2.954520615573979, 3.5252684725689227, 0, 8200, 13, 6, 20, 0]
  - [83, 10, 3.161670031476396, 3.489613549125119, 0, 8300, 12, 6, 20, 0]
  - [84, 10, 3.3302808485098234, 3.8141154975853064, 0, 8401, 10, 6, 20, 0]
  - [85, 10, 3.3237819156884636, 3.535807458084127, 0, 8500, 12, 6, 20, 0]
  - [86, 10, 3.675682242316502, 3.715339656672178, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 2.941098841976274, 3.752269290037442, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 3.0961590429524812, 3.5387099461815557, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 3.2431685215985158, 3.526869709431691, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 3.0031400269564603, 3.4410444915228893, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 3.0262072925152195, 3.3300869194466816, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 3.542918123899068, 3.601487320669861, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 2.750622597554454, 3.3849288836673104, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 3.2025572057784437, 3.4931714526243334, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 2.2808006539508447, 3.1250222843871156, 0, 9500, 8, 6, 20, 0]
  - [96, 10, 3.010552090416819, 3.3273114424036816, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 2.6412198355672016, 3.086825167961522, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 2.630970530790435, 3.2628605357348754, 0, 9800, 9, 6, 20, 0]
  - [99, 10, 2.8288741405289954, 3.230250849592854, 0, 9900, 10, 6, 20, 0]
# checksum fnv1a64 bbf18cd58197cb0c
